//! Rewriting the start values in the model description and in the documentation's
//! variable table, byte for byte around them.

use super::{Layout, Start};
use crate::error::{Error, Result};

/// Where a variable's start value sits in the XML text.
#[derive(Debug, Clone, PartialEq)]
pub struct StartLocation {
    /// The type element's tag (`Real`, ...).
    pub element: String,
    /// Byte range of the start attribute's value, or None when the element has none.
    pub value_range: Option<std::ops::Range<usize>>,
    /// Byte offset just after the type element's tag name (where a missing attribute goes).
    pub after_tag: usize,
    /// The current start text, if any.
    pub current: Option<String>,
    /// 1-based line of the type element.
    pub line: usize,
}

/// Finds the start value of variable `name` in `xml` (FMI 2: the type element of its
/// `ScalarVariable`; FMI 3: its variable element in `ModelVariables`).
pub fn locate_start(doc: &roxmltree::Document, xml: &str, name: &str) -> Option<StartLocation> {
    let ty = match doc
        .descendants()
        .find(|n| n.has_tag_name("ScalarVariable") && n.attribute("name") == Some(name))
    {
        Some(sv) => sv.children().find(|c| c.is_element())?,
        None => doc
            .descendants()
            .find(|n| n.has_tag_name("ModelVariables"))?
            .children()
            .find(|n| n.is_element() && n.attribute("name") == Some(name))?,
    };
    let tag = ty.tag_name().name().to_string();
    let start = ty.attributes().find(|a| a.name() == "start");
    let element_start = ty.range().start;
    // `<` + the tag as written (possibly with a prefix).
    let written = &xml[element_start + 1..];
    let tag_len = written
        .find(|c: char| c.is_whitespace() || c == '/' || c == '>')
        .unwrap_or(0);
    Some(StartLocation {
        element: tag,
        value_range: start.map(|a| a.range_value()),
        after_tag: element_start + 1 + tag_len,
        current: start.map(|a| a.value().to_string()),
        line: doc.text_pos_at(element_start).row as usize,
    })
}

/// Rewrites the start attribute of every variable in `values`, changing nothing else.
pub fn rewrite_model_description(xml: &str, values: &[Start], name: &str) -> Result<String> {
    let doc = roxmltree::Document::parse(xml)
        .map_err(|e| Error::input(format!("{name}: modelDescription.xml is not XML: {e}")))?;
    let mut edits: Vec<(std::ops::Range<usize>, String)> = Vec::new();
    let kind = match Layout::of(xml) {
        Some(Layout::Fmi3) => "variable",
        _ => "ScalarVariable",
    };
    for value in values {
        let var = &value.name;
        let loc = locate_start(&doc, xml, var).ok_or_else(|| {
            Error::input(format!(
                "{name}: modelDescription.xml has no {kind} named \"{var}\" with a type \
                 element: this base FMU is not a PneumaticPFC FMU of a compatible version"
            ))
        })?;
        if loc.element != value.element {
            return Err(Error::input(format!(
                "{name}: modelDescription.xml, line {}: variable \"{var}\" is <{}>, expected \
                 <{}>: this base FMU is not a PneumaticPFC FMU of a compatible version",
                loc.line, loc.element, value.element
            )));
        }
        // A start that already has this value keeps its text ("315" stays "315").
        let same = loc.current.as_deref().is_some_and(|c| value.matches(c));
        match loc.value_range {
            Some(_) if same => {}
            Some(r) => edits.push((r, value.text())),
            None => edits.push((
                loc.after_tag..loc.after_tag,
                format!(" start=\"{}\"", value.text()),
            )),
        }
    }
    edits.sort_by_key(|(r, _)| std::cmp::Reverse(r.start));
    let mut out = xml.to_string();
    for (r, text) in edits {
        out.replace_range(r, &text);
    }
    Ok(out)
}

/// Rewrites the start column of the documentation's variable table, whose rows are
/// `<tr><td>name</td><td>causality</td><td>variability</td><td>type</td><td>start</td>...`.
/// Returns the new text and the names whose row was not found.
pub fn rewrite_documentation(html: &str, values: &[Start]) -> (String, Vec<String>) {
    let mut out = html.to_string();
    let mut missing = Vec::new();
    for value in values {
        let name = &value.name;
        let row = format!("<tr><td>{name}</td>");
        let Some(row_start) = out.find(&row) else {
            missing.push(name.clone());
            continue;
        };
        // Skip to the fifth cell.
        let mut at = row_start;
        let mut ok = true;
        for _ in 0..4 {
            match out[at..].find("<td>") {
                Some(p) => at += p + 4,
                None => ok = false,
            }
        }
        let cell = out[at..].find("<td>").map(|p| at + p + 4);
        match (ok, cell) {
            (true, Some(cell_start)) => match out[cell_start..].find("</td>") {
                Some(len) => out.replace_range(cell_start..cell_start + len, &value.text()),
                None => missing.push(name.clone()),
            },
            _ => missing.push(name.clone()),
        }
    }
    (out, missing)
}

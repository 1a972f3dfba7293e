//! `pfc fmu`: the re-packaged FMU has the parameters as start values (in modelDescription.xml
//! and resources/start_values.txt), the base's binary and GUID, and nothing else changed in the
//! XML. The base is a stand-in built here from the repository's modelDescription.xml (so the
//! test does not need the release build); the same checks run on the built FMU, `$PFC_FMU`
//! (set by `make rust-test`) or `target/fmu/PneumaticPFC.fmu`, and fail when it is missing.

mod common;

use common::*;
use std::collections::HashMap;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

const MODEL_DESCRIPTION: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../modelDescription.xml");

/// Parameters with awkward values (none equals the default).
const PARAMS: &str = "alpha = 0.30000000000000004\ncoincidence_horizon = 5\nobserver = \"full\"\n\
observer_pole = 0.12345678901234568\nu_min = -200.5\nu_max = 250.25\noffset_free = true\nhold_band = 0.025\n";

fn stand_in_base(dir: &Path) -> PathBuf {
    let xml = std::fs::read_to_string(MODEL_DESCRIPTION).expect("repository modelDescription.xml");
    let path = dir.join("base.fmu");
    let mut w = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let opt = zip::write::SimpleFileOptions::default();
    w.start_file("modelDescription.xml", opt).unwrap();
    w.write_all(xml.as_bytes()).unwrap();
    w.start_file("binaries/linux64/PneumaticPFC.so", opt)
        .unwrap();
    w.write_all(
        &(0..4096u32)
            .map(|i| (i * 31 % 251) as u8)
            .collect::<Vec<_>>(),
    )
    .unwrap();
    w.start_file("documentation/index.html", opt).unwrap();
    w.write_all(
        b"<table>\n<tr><td>alpha</td><td>parameter</td><td>tunable</td><td>Real</td><td>0.9</td><td></td><td>d</td></tr>\n</table>\n",
    )
    .unwrap();
    w.finish().unwrap();
    path
}

fn entries(path: &Path) -> HashMap<String, Vec<u8>> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut b = Vec::new();
            f.read_to_end(&mut b).unwrap();
            (f.name().to_string(), b)
        })
        .collect()
}

/// The XML with every start attribute's value blanked.
fn without_starts(xml: &str) -> String {
    let mut out = String::new();
    let mut rest = xml;
    while let Some(p) = rest.find(" start=\"") {
        out.push_str(&rest[..p + 8]);
        rest = &rest[p + 8..];
        let end = rest.find('"').unwrap();
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

fn start_of(doc: &roxmltree::Document, name: &str) -> (String, String) {
    let sv = doc
        .descendants()
        .find(|n| n.has_tag_name("ScalarVariable") && n.attribute("name") == Some(name))
        .unwrap_or_else(|| panic!("variable {name}"));
    let ty = sv.children().find(|c| c.is_element()).unwrap();
    (
        ty.tag_name().name().to_string(),
        ty.attribute("start").unwrap_or("").to_string(),
    )
}

fn expected() -> Vec<(String, &'static str, String)> {
    let mut v: Vec<(String, &str, String)> = vec![
        ("alpha".into(), "Real", "0.30000000000000004".into()),
        ("coincidence_horizon".into(), "Integer", "5".into()),
        ("observer".into(), "Enumeration", "1".into()),
        ("observer_pole".into(), "Real", "0.12345678901234568".into()),
        ("u_min".into(), "Real", "-200.5".into()),
        ("u_max".into(), "Real", "250.25".into()),
        ("sample_period".into(), "Real", "0.01".into()),
        ("offset_free".into(), "Boolean", "true".into()),
        ("hold_band".into(), "Real", "0.025".into()),
    ];
    let (a, b) = (PAPER_A, PAPER_B);
    for i in 0..8 {
        v.push((
            format!("a[{}]", i + 1),
            "Real",
            a.get(i).copied().unwrap_or(0.0).to_string(),
        ));
        v.push((
            format!("b[{}]", i + 1),
            "Real",
            b.get(i).copied().unwrap_or(0.0).to_string(),
        ));
    }
    v
}

fn same_value(ty: &str, got: &str, want: &str) -> bool {
    match ty {
        "Real" => {
            got.parse::<f64>().ok().map(f64::to_bits) == want.parse::<f64>().ok().map(f64::to_bits)
        }
        _ => got == want,
    }
}

fn check_repackaged(dir: &Path, base: &Path) {
    write_params(dir, "my.toml", PARAMS);
    let stdout = pfc_ok(
        dir,
        &[
            "fmu",
            "--params",
            "my.toml",
            "-o",
            "My.fmu",
            "--base",
            base.to_str().unwrap(),
        ],
    );
    println!("{stdout}");
    let old = entries(base);
    let new = entries(&dir.join("My.fmu"));
    for e in [
        "modelDescription.xml",
        "binaries/linux64/PneumaticPFC.so",
        "resources/start_values.txt",
    ] {
        assert!(new.contains_key(e), "{e} missing");
    }
    assert_eq!(
        new["binaries/linux64/PneumaticPFC.so"],
        old["binaries/linux64/PneumaticPFC.so"]
    );
    for (name, bytes) in &old {
        if !matches!(
            name.as_str(),
            "modelDescription.xml" | "documentation/index.html" | "resources/start_values.txt"
        ) {
            assert_eq!(&new[name], bytes, "{name} changed");
        }
    }
    assert_eq!(
        new.len(),
        old.len() + usize::from(!old.contains_key("resources/start_values.txt")),
        "files added: {:?}",
        new.keys()
            .filter(|k| !old.contains_key(*k))
            .collect::<Vec<_>>()
    );
    let old_xml = String::from_utf8(old["modelDescription.xml"].clone()).unwrap();
    let xml = String::from_utf8(new["modelDescription.xml"].clone()).unwrap();
    assert_eq!(
        without_starts(&xml),
        without_starts(&old_xml),
        "more than start values changed"
    );
    let doc = roxmltree::Document::parse(&xml).unwrap();
    let old_doc = roxmltree::Document::parse(&old_xml).unwrap();
    assert_eq!(
        doc.root_element().attribute("guid"),
        old_doc.root_element().attribute("guid")
    );

    let txt = String::from_utf8(new["resources/start_values.txt"].clone()).unwrap();
    let listed: Vec<(String, String)> = txt
        .lines()
        .map(|l| l.split('#').next().unwrap().trim())
        .filter(|l| !l.is_empty())
        .map(|l| {
            let (n, v) = l.split_once('=').expect("name = value");
            (n.trim().to_string(), v.trim().to_string())
        })
        .collect();
    let expected = expected();
    assert_eq!(listed.len(), expected.len(), "{txt}");
    for (name, ty, want) in &expected {
        let (tag, got) = start_of(&doc, name);
        assert_eq!(&tag, ty, "{name}");
        assert!(
            same_value(ty, &got, want),
            "{name}: XML start {got}, expected {want}"
        );
        let in_txt: Vec<&String> = listed
            .iter()
            .filter(|(n, _)| n == name)
            .map(|(_, v)| v)
            .collect();
        assert_eq!(in_txt.len(), 1, "{name} in start_values.txt:\n{txt}");
        assert!(
            same_value(ty, in_txt[0], want),
            "{name}: start_values.txt {}, expected {want}",
            in_txt[0]
        );
    }
    check_documentation(&old, &new, &expected);
}

/// The cells of an HTML table row `<tr><td>..</td>..</tr>` (empty for any other line).
fn cells(line: &str) -> Vec<&str> {
    line.split("<td>")
        .skip(1)
        .map(|c| c.split("</td>").next().unwrap_or(""))
        .collect()
}

/// documentation/index.html: present in both, and changed only in the start column of
/// the rows of the parameters that were set, which show the new values.
fn check_documentation(
    old: &HashMap<String, Vec<u8>>,
    new: &HashMap<String, Vec<u8>>,
    expected: &[(String, &'static str, String)],
) {
    const DOC: &str = "documentation/index.html";
    assert!(old.contains_key(DOC), "the base has no {DOC}");
    let new_html = String::from_utf8(new.get(DOC).expect("documentation dropped").clone())
        .expect("UTF-8 documentation");
    let old_html = String::from_utf8(old[DOC].clone()).unwrap();
    assert!(new_html.contains("<tr><td>alpha</td><td>parameter</td><td>tunable</td><td>Real</td><td>0.30000000000000004</td>"), "{new_html}");
    let (old_lines, new_lines): (Vec<&str>, Vec<&str>) =
        (old_html.lines().collect(), new_html.lines().collect());
    assert_eq!(old_lines.len(), new_lines.len(), "lines added or removed");
    for (was, now) in old_lines.iter().zip(&new_lines) {
        if was == now {
            continue;
        }
        let (a, b) = (cells(was), cells(now));
        assert!(
            a.len() >= 5 && a.len() == b.len(),
            "changed: {was:?} -> {now:?}"
        );
        let (name, ty, want) = expected
            .iter()
            .find(|(n, _, _)| n == a[0])
            .unwrap_or_else(|| panic!("row of {} changed: {now:?}", a[0]));
        for i in (0..a.len()).filter(|&i| i != 4) {
            assert_eq!(a[i], b[i], "{name}: column {i} changed");
        }
        if *ty == "Real" {
            assert!(
                same_value(ty, b[4], want),
                "{name}: documented start {}",
                b[4]
            );
        }
    }
}

#[test]
fn repackaged_fmu_carries_the_parameters_and_the_base_binary() {
    let dir = tempfile::tempdir().unwrap();
    let base = stand_in_base(dir.path());
    check_repackaged(dir.path(), &base);
}

#[test]
fn repackaged_built_fmu_carries_the_parameters_and_its_binary() {
    let path = std::env::var_os("PFC_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu/PneumaticPFC.fmu")
        });
    assert!(
        path.exists(),
        "{} is missing: build it with `make fmu` (or set PFC_FMU)",
        path.display()
    );
    let dir = tempfile::tempdir().unwrap();
    check_repackaged(dir.path(), &path);
}

#[test]
fn bad_fmu_inputs_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    write_params(d, "my.toml", PARAMS);
    assert_input_error(
        d,
        &[
            "fmu", "--params", "my.toml", "-o", "x.fmu", "--base", "nope.fmu",
        ],
        &["nope.fmu", "cannot be opened"],
    );
    std::fs::write(d.join("text.fmu"), "not a zip").unwrap();
    assert_input_error(
        d,
        &[
            "fmu", "--params", "my.toml", "-o", "x.fmu", "--base", "text.fmu",
        ],
        &["text.fmu", "not a readable FMU"],
    );

    let zip_with = |name: &str, files: &[(&str, &str)]| {
        let mut w = zip::ZipWriter::new(std::fs::File::create(d.join(name)).unwrap());
        for (n, c) in files {
            w.start_file(*n, zip::write::SimpleFileOptions::default())
                .unwrap();
            w.write_all(c.as_bytes()).unwrap();
        }
        w.finish().unwrap();
    };
    let xml = std::fs::read_to_string(MODEL_DESCRIPTION).unwrap();
    zip_with("nobin.fmu", &[("modelDescription.xml", &xml)]);
    assert_input_error(
        d,
        &[
            "fmu",
            "--params",
            "my.toml",
            "-o",
            "x.fmu",
            "--base",
            "nobin.fmu",
        ],
        &["has no binaries/linux64/PneumaticPFC.so"],
    );
    let renamed = xml.replace("name=\"observer_pole\"", "name=\"pole\"");
    zip_with(
        "old.fmu",
        &[
            ("modelDescription.xml", &renamed),
            ("binaries/linux64/PneumaticPFC.so", "x"),
        ],
    );
    assert_input_error(
        d,
        &[
            "fmu", "--params", "my.toml", "-o", "x.fmu", "--base", "old.fmu",
        ],
        &["no ScalarVariable named \"observer_pole\""],
    );
    let base = stand_in_base(d);
    write_params(d, "bad.toml", "u_max = -400\n");
    assert_input_error(
        d,
        &[
            "fmu",
            "--params",
            "bad.toml",
            "-o",
            "x.fmu",
            "--base",
            base.to_str().unwrap(),
        ],
        &["bad.toml, line 4", "u_min"],
    );
    assert!(!d.join("x.fmu").exists(), "nothing is written on error");
}

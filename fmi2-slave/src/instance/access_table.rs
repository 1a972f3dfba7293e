//! What the value accessors need to know of each value reference, precomputed once per
//! instance from the variable table: the variable, its type and whether it may be set now,
//! as one flag byte. With it, the hot path of a get is a bounds check, a flag test and a load,
//! and the one of a set a bounds check, a flag test, a finiteness test and a store. Nothing
//! here is specific to an FMI version: any export layer maps its value types onto the kind
//! flags.

use crate::variables::{Causality, Kind, Variability, VariableInfo};

/// The largest value reference the table holds directly; a model with larger ones (sparse
/// value references) finds those through the variable table's own lookup.
const MAX_DIRECT: u32 = 4096;

/// One value reference: its variable and what may be done with it, as flags.
#[derive(Debug, Clone, Copy)]
pub struct Access<V> {
    /// The variable.
    pub variable: V,
    /// [`Access::REAL`] ... [`Access::FAST_REAL_READ`].
    pub flags: u8,
    /// For a Real input the model stores as it is: its element of
    /// [`crate::Model::real_inputs`]; [`Access::NO_REAL_INPUT`] for every other variable.
    pub real_input: u8,
}

impl<V: Copy> Access<V> {
    /// Of type Real.
    pub const REAL: u8 = 1;
    /// Of type Integer.
    pub const INTEGER: u8 = 1 << 1;
    /// An enumeration.
    pub const ENUMERATION: u8 = 1 << 2;
    /// Of type Boolean.
    pub const BOOLEAN: u8 = 1 << 3;
    /// May be set in every state where a setter is legal (an input, a tunable parameter).
    pub const SETTABLE: u8 = 1 << 4;
    /// May be set before initialisation ends only (a fixed parameter).
    pub const SETTABLE_BEFORE_STEPPING: u8 = 1 << 5;
    /// A parameter: setting it while stepping retunes the model.
    pub const PARAMETER: u8 = 1 << 6;
    /// A Real that the fast path of fmi2GetReal may read: set with [`Access::REAL`] by
    /// [`Access::of`], cleared only by [`AccessTable::keep_fast_real_reads`] (for the glue
    /// of another FMI version whose value references differ for some variables).
    pub const FAST_REAL_READ: u8 = 1 << 7;
    /// [`Access::real_input`] of a variable that is not a Real input stored as it is (past
    /// every array of inputs, whose indices the table holds below 255).
    pub const NO_REAL_INPUT: u8 = u8::MAX;

    /// The flag of a variable of `kind`.
    pub const fn kind_flag(kind: Kind) -> u8 {
        match kind {
            Kind::Real => Self::REAL,
            Kind::Integer => Self::INTEGER,
            Kind::Enumeration => Self::ENUMERATION,
            Kind::Boolean => Self::BOOLEAN,
        }
    }

    /// The kind flags of the kinds an accessor `accepts` (constant once inlined).
    #[inline(always)]
    pub fn kinds(accepts: impl Fn(Kind) -> bool) -> u8 {
        [Kind::Real, Kind::Integer, Kind::Enumeration, Kind::Boolean]
            .into_iter()
            .filter(|&k| accepts(k))
            .fold(0, |flags, k| flags | Self::kind_flag(k))
    }

    /// The access to the variable `info` describes, by FMI's causality and variability
    /// rules.
    pub fn of(info: &VariableInfo<V>) -> Self {
        let setting = match (info.causality, info.variability) {
            (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => Self::SETTABLE,
            (Causality::Parameter, Variability::Fixed) => Self::SETTABLE_BEFORE_STEPPING,
            _ => 0,
        };
        let parameter = if info.causality == Causality::Parameter {
            Self::PARAMETER
        } else {
            0
        };
        let fast_read = if info.kind == Kind::Real {
            Self::FAST_REAL_READ
        } else {
            0
        };
        Access {
            variable: info.variable,
            flags: Self::kind_flag(info.kind) | setting | parameter | fast_read,
            real_input: Self::NO_REAL_INPUT,
        }
    }

    /// [`Access::of`] with the element `index` gives (of the model's array of Real inputs
    /// stored as they are) for a Real input: [`Access::real_input`] is that element if it
    /// is below 255, else [`Access::NO_REAL_INPUT`], as for every other variable.
    pub fn with_real_input(info: &VariableInfo<V>, index: impl Fn(V) -> Option<usize>) -> Self {
        let mut access = Self::of(info);
        if access.flags == Self::REAL | Self::SETTABLE | Self::FAST_REAL_READ {
            access.real_input = index(info.variable)
                .and_then(|i| u8::try_from(i).ok())
                .unwrap_or(Self::NO_REAL_INPUT);
        }
        access
    }
}

/// The [`Access`] of every value reference of a model.
#[derive(Debug)]
pub struct AccessTable<V: 'static> {
    /// By value reference up to the largest one (at most [`MAX_DIRECT`]); flags 0 where
    /// the model has no variable.
    direct: Box<[Access<V>]>,
    /// The value references past `direct`, sorted.
    sparse: Box<[(u32, Access<V>)]>,
}

impl<V: Copy> AccessTable<V> {
    /// The table of the variables `all`, with no Real input stored as it is (every set
    /// takes the full path).
    pub fn new(all: &'static [VariableInfo<V>]) -> Self {
        Self::with_real_inputs(all, |_| None)
    }

    /// The table of the variables `all`; `index` gives the element of the model's array of
    /// Real inputs stored as they are of each Real input that is one
    /// ([`crate::Model::real_input_index`]).
    pub fn with_real_inputs(
        all: &'static [VariableInfo<V>],
        index: impl Fn(V) -> Option<usize>,
    ) -> Self {
        let Some(first) = all.first() else {
            return AccessTable {
                direct: Box::new([]),
                sparse: Box::new([]),
            };
        };
        let len = all
            .iter()
            .map(|v| v.value_reference)
            .filter(|&vr| vr <= MAX_DIRECT)
            .max()
            .map_or(0, |vr| vr as usize + 1);
        let absent = Access {
            variable: first.variable,
            flags: 0,
            real_input: Access::<V>::NO_REAL_INPUT,
        };
        let mut direct = vec![absent; len].into_boxed_slice();
        let mut sparse = Vec::new();
        for info in all {
            let access = Access::with_real_input(info, &index);
            match direct.get_mut(info.value_reference as usize) {
                Some(slot) => *slot = access,
                None => sparse.push((info.value_reference, access)),
            }
        }
        sparse.sort_by_key(|&(vr, _)| vr);
        AccessTable {
            direct,
            sparse: sparse.into_boxed_slice(),
        }
    }

    /// The access to value reference `vr`; `None` if the model has no such variable.
    #[inline(always)]
    pub fn get(&self, vr: u32) -> Option<&Access<V>> {
        match self.direct.get(vr as usize) {
            Some(access) if access.flags != 0 => Some(access),
            Some(_) => None,
            None => self.sparse(vr),
        }
    }

    /// The access to value reference `vr` in the direct table only (flags 0 where the model
    /// has no variable); `None` past it. For fast paths that leave anything else to the
    /// full path.
    #[inline(always)]
    pub fn direct(&self, vr: u32) -> Option<&Access<V>> {
        self.direct.get(vr as usize)
    }

    /// The value references in the direct table whose [`Access::real_input`] is an element
    /// (not [`Access::NO_REAL_INPUT`]): every value reference a fast path may store as a
    /// Real input as it is.
    pub fn real_input_vrs(&self) -> impl Iterator<Item = u32> + '_ {
        (0u32..)
            .zip(self.direct.iter())
            .filter(|(_, a)| a.real_input != Access::<V>::NO_REAL_INPUT)
            .map(|(vr, _)| vr)
    }

    /// Clears [`Access::FAST_REAL_READ`] of every value reference of the direct table that
    /// `keep` refuses: the fast path of fmi2GetReal then declines it, for the full path.
    pub fn keep_fast_real_reads(&mut self, keep: impl Fn(u32) -> bool) {
        for (vr, access) in (0u32..).zip(self.direct.iter_mut()) {
            if !keep(vr) {
                access.flags &= !Access::<V>::FAST_REAL_READ;
            }
        }
    }

    /// [`AccessTable::get`] past the direct table.
    #[cold]
    #[inline(never)]
    fn sparse(&self, vr: u32) -> Option<&Access<V>> {
        let i = self.sparse.binary_search_by_key(&vr, |&(v, _)| v).ok()?;
        Some(&self.sparse[i].1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(kind: Kind, causality: Causality, variability: Variability) -> VariableInfo<u32> {
        VariableInfo {
            name: "v",
            value_reference: 1,
            variable: 1,
            kind,
            causality,
            variability,
        }
    }

    /// Rows of every kind of access, with a gap (vr 3), a value reference past the direct
    /// table and one just at its end.
    static ROWS: [VariableInfo<u32>; 6] = [
        VariableInfo {
            name: "input",
            value_reference: 1,
            variable: 1,
            kind: Kind::Real,
            causality: Causality::Input,
            variability: Variability::Discrete,
        },
        VariableInfo {
            name: "tunable",
            value_reference: 2,
            variable: 2,
            kind: Kind::Integer,
            causality: Causality::Parameter,
            variability: Variability::Tunable,
        },
        VariableInfo {
            name: "fixed",
            value_reference: 4,
            variable: 4,
            kind: Kind::Enumeration,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
        },
        VariableInfo {
            name: "output",
            value_reference: 5,
            variable: 5,
            kind: Kind::Boolean,
            causality: Causality::Output,
            variability: Variability::Discrete,
        },
        VariableInfo {
            name: "far",
            value_reference: 1_000_000,
            variable: 6,
            kind: Kind::Real,
            causality: Causality::Input,
            variability: Variability::Continuous,
        },
        VariableInfo {
            name: "edge",
            value_reference: MAX_DIRECT,
            variable: 7,
            kind: Kind::Real,
            causality: Causality::CalculatedParameter,
            variability: Variability::Fixed,
        },
    ];

    #[test]
    fn flags_follow_causality_variability_and_type() {
        type A = Access<u32>;
        let flags = |info| Access::of(&info).flags;
        assert_eq!(
            flags(row(Kind::Real, Causality::Input, Variability::Continuous)),
            A::REAL | A::SETTABLE | A::FAST_REAL_READ
        );
        assert_eq!(
            flags(row(
                Kind::Integer,
                Causality::Parameter,
                Variability::Tunable
            )),
            A::INTEGER | A::SETTABLE | A::PARAMETER
        );
        assert_eq!(
            flags(row(
                Kind::Enumeration,
                Causality::Parameter,
                Variability::Fixed
            )),
            A::ENUMERATION | A::SETTABLE_BEFORE_STEPPING | A::PARAMETER
        );
        assert_eq!(
            flags(row(Kind::Real, Causality::Parameter, Variability::Constant)),
            A::REAL | A::PARAMETER | A::FAST_REAL_READ
        );
        for causality in [
            Causality::CalculatedParameter,
            Causality::Output,
            Causality::Local,
            Causality::Independent,
        ] {
            assert_eq!(
                flags(row(Kind::Boolean, causality, Variability::Tunable)),
                A::BOOLEAN,
                "{causality:?}"
            );
        }
        assert_eq!(A::kinds(|k| k == Kind::Real), A::REAL);
        assert_eq!(A::kinds(Kind::is_integer), A::INTEGER | A::ENUMERATION);
    }

    #[test]
    fn every_value_reference_is_found_and_no_other() {
        let table = AccessTable::new(&ROWS);
        for info in &ROWS {
            let access = table.get(info.value_reference).expect("declared");
            assert_eq!(access.variable, info.variable, "{}", info.name);
            assert_eq!(access.flags, Access::of(info).flags, "{}", info.name);
        }
        for vr in [0, 3, 6, MAX_DIRECT - 1, MAX_DIRECT + 1, 999_999, u32::MAX] {
            assert!(table.get(vr).is_none(), "value reference {vr}");
        }
        let empty = AccessTable::<u32>::new(&[]);
        assert!(empty.get(0).is_none() && empty.get(1).is_none());
    }
}

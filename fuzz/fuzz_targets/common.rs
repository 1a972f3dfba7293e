//! Shared by the fuzz targets: driving one FMU's exports through the C ABI.
#![allow(dead_code)]

use fmi::fmi2::binding as fmi2;

/// The controller's test support (instantiation, callbacks, the output value references
/// from the generated variable table), shared with the tests and benches.
#[path = "../../tests/support/mod.rs"]
pub mod support;

pub use support::callbacks;

/// The controller FMU's driver, for every target that fuzzes it.
pub mod pfc {
    use super as common;
    crate::fmu_driver!(
        pneumatic_pfc::fmi2::exports,
        pneumatic_pfc::fmi2::variables::GUID
    );
}

pub const OK: fmi2::fmi2Status = fmi2::fmi2Status_fmi2OK;
pub const ERROR: fmi2::fmi2Status = fmi2::fmi2Status_fmi2Error;

/// Reads little-endian values off the fuzzer's bytes (zeros when they run out).
pub struct Bytes<'a>(pub &'a [u8]);

impl Bytes<'_> {
    pub fn u8(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }
    pub fn u64(&mut self) -> u64 {
        (0..8).fold(0, |v, i| v | u64::from(self.u8()) << (8 * i))
    }
    pub fn f64(&mut self) -> f64 {
        f64::from_bits(self.u64())
    }
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// FNV-1a 64, the FMU-state checksum.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// `blob`'s header with `payload`, its length and the checksum made right.
pub fn reseal(blob: &[u8], payload: &[u8]) -> Vec<u8> {
    let guid_len = u32::from_le_bytes(blob[8..12].try_into().unwrap()) as usize;
    let head = 12 + guid_len + 12;
    let mut out = blob[..head].to_vec();
    out[head - 4..head].copy_from_slice(&(payload.len() as u32).to_le_bytes());
    out.extend_from_slice(payload);
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// `blob`'s payload.
pub fn payload(blob: &[u8]) -> &[u8] {
    let guid_len = u32::from_le_bytes(blob[8..12].try_into().unwrap()) as usize;
    &blob[12 + guid_len + 12..blob.len() - 8]
}

/// Defines `Fmu`, an instance of the FMU whose exports are at `$x` with GUID `$guid`.
#[macro_export]
macro_rules! fmu_driver {
    ($x:path, $guid:expr) => {
        use $x as x;

        pub struct Fmu {
            pub c: fmi::fmi2::binding::fmi2Component,
            _callbacks: Box<fmi::fmi2::binding::fmi2CallbackFunctions>,
        }

        #[allow(dead_code)]
        impl Fmu {
            pub fn new() -> Self {
                let callbacks = common::callbacks();
                let guid = std::ffi::CString::new($guid).unwrap();
                let c = unsafe {
                    x::fmi2Instantiate(
                        c"fuzz".as_ptr(),
                        fmi::fmi2::binding::fmi2Type_fmi2CoSimulation,
                        guid.as_ptr(),
                        std::ptr::null(),
                        &*callbacks,
                        0,
                        0,
                    )
                };
                assert!(!c.is_null());
                Fmu {
                    c,
                    _callbacks: callbacks,
                }
            }

            pub fn running() -> Self {
                let f = Fmu::new();
                assert_eq!(f.init(), common::OK);
                f
            }

            pub fn init(&self) -> fmi::fmi2::binding::fmi2Status {
                assert_eq!(
                    unsafe { x::fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0) },
                    common::OK
                );
                assert_eq!(
                    unsafe { x::fmi2EnterInitializationMode(self.c) },
                    common::OK
                );
                unsafe { x::fmi2ExitInitializationMode(self.c) }
            }

            /// The current state as bytes.
            pub fn blob(&self) -> Vec<u8> {
                let mut s: fmi::fmi2::binding::fmi2FMUstate = std::ptr::null_mut();
                assert_eq!(unsafe { x::fmi2GetFMUstate(self.c, &mut s) }, common::OK);
                let mut size = 0usize;
                assert_eq!(
                    unsafe { x::fmi2SerializedFMUstateSize(self.c, s, &mut size) },
                    common::OK
                );
                let mut bytes = vec![0u8; size];
                assert_eq!(
                    unsafe { x::fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr().cast(), size) },
                    common::OK
                );
                assert_eq!(unsafe { x::fmi2FreeFMUstate(self.c, &mut s) }, common::OK);
                bytes
            }

            /// Restores `bytes`; false if refused (then `*FMUstate` must stay NULL).
            pub fn restore(&self, bytes: &[u8]) -> bool {
                let mut s: fmi::fmi2::binding::fmi2FMUstate = std::ptr::null_mut();
                let status = unsafe {
                    x::fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s)
                };
                if status != common::OK {
                    assert_eq!(status, common::ERROR);
                    assert!(s.is_null());
                    return false;
                }
                assert_eq!(unsafe { x::fmi2SetFMUstate(self.c, s) }, common::OK);
                assert_eq!(unsafe { x::fmi2FreeFMUstate(self.c, &mut s) }, common::OK);
                true
            }

            /// After a restore: if stepping is possible, `steps` steps of `h` with finite
            /// outputs `outputs` after each; every call returns OK or Error, never Fatal.
            pub fn step_and_check(&self, steps: usize, h: f64, outputs: &[u32]) {
                let mut t = 0.0;
                let kind = fmi::fmi2::binding::fmi2StatusKind_fmi2LastSuccessfulTime;
                if unsafe { x::fmi2GetRealStatus(self.c, kind, &mut t) } != common::OK {
                    return;
                }
                let mut out = vec![0.0; outputs.len()];
                for _ in 0..steps {
                    let s = unsafe { x::fmi2DoStep(self.c, t, h, 1) };
                    assert!(s == common::OK || s == common::ERROR, "fmi2DoStep: {s}");
                    if s == common::OK {
                        t += h;
                    }
                    let s = unsafe {
                        x::fmi2GetReal(self.c, outputs.as_ptr(), outputs.len(), out.as_mut_ptr())
                    };
                    assert_eq!(s, common::OK);
                    assert!(out.iter().all(|v| v.is_finite()), "outputs {out:?}");
                }
            }
        }

        impl Drop for Fmu {
            fn drop(&mut self) {
                unsafe { x::fmi2FreeInstance(self.c) };
            }
        }
    };
}

//! Random sequences of FMI 2.0 calls (see tests/fuzz_driver/mod.rs for the encoding and the
//! checks).
#![no_main]

#[path = "../../tests/fuzz_driver/mod.rs"]
mod driver;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    driver::api_sequence(data);
});

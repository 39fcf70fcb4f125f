//! Issue 8, part 5 (the bounded, seeded counterpart of the fuzz target in `fuzz/`): random FMI
//! call sequences with valid, borderline and invalid arguments through the C ABI of the packed
//! MaglevBridge.so. The interpreter and its invariants are in `reliability_common/sequence.rs`,
//! shared with the libFuzzer target; here SplitMix64 with fixed seeds chooses the bytes, so a
//! failure reproduces exactly (`RELIABILITY_SEED` and `RELIABILITY_SEQUENCES` override).

mod reliability_common;

use reliability_common::sequence::{self, Functions, Model};
use reliability_common::*;
use std::time::Instant;

macro_rules! from_library {
    (() $( $name:ident ( $( $arg:ident : $argty:ty ),* ) -> $ret:ty ; )*) => {
        Functions { $( $name: fmi().$name, )* }
    };
}

fn splitmix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

fn setup() -> (Functions, Model) {
    let f: Functions = fmi2_export::__fmi2_functions!((from_library));
    let iface =
        maglev_bridge::models::maglev_bridge::interface(maglev_bridge::models::maglev_bridge::DEFAULT_SLOTS)
            .unwrap();
    (f, Model::from_interface(&iface))
}

#[test]
fn twenty_thousand_random_calls_keep_every_invariant() {
    let (f, model) = setup();
    let env = |n: &str, d: u64| std::env::var(n).ok().and_then(|s| s.parse().ok()).unwrap_or(d);
    let seed = env("RELIABILITY_SEED", 0x8a61_ee5e);
    let sequences = env("RELIABILITY_SEQUENCES", 200);
    let start = Instant::now();
    let mut calls = 0;
    for k in 0..sequences {
        let mut state = seed ^ k.wrapping_mul(0x2545_f491_4f6c_dd1d);
        // 2 KiB of choices: a sequence of roughly a hundred calls.
        let bytes: Vec<u8> = (0..256).flat_map(|_| splitmix(&mut state).to_le_bytes()).collect();
        let n = unsafe { sequence::run(&f, fmi().logger, &model, &bytes) };
        calls += n;
    }
    println!("{sequences} sequences, {calls} calls in {:.1} s", start.elapsed().as_secs_f64());
    assert!(sequences < 200 || calls >= 20_000, "{calls} calls");
}

/// The fuzz corpus (`fuzz/corpus/call_sequence/`, findings included as `regression-*`) replayed
/// through the packed FMU without sanitizers. `RELIABILITY_INPUT=<file>` replays that file only
/// (`SEQUENCE_TRACE=1` prints its calls).
#[test]
fn every_fuzz_corpus_input_keeps_every_invariant() {
    let (f, model) = setup();
    let files: Vec<std::path::PathBuf> = match std::env::var_os("RELIABILITY_INPUT") {
        Some(path) => vec![path.into()],
        None => {
            let corpus =
                std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/corpus/call_sequence");
            std::fs::read_dir(corpus).unwrap().map(|e| e.unwrap().path()).collect()
        }
    };
    assert!(!files.is_empty());
    let regressions = files.iter().filter(|p| p.to_string_lossy().contains("regression-")).count();
    let mut calls = 0;
    for path in &files {
        let bytes = std::fs::read(path).unwrap();
        calls += unsafe { sequence::run(&f, fmi().logger, &model, &bytes) };
    }
    println!("{} inputs ({regressions} regressions), {calls} calls", files.len());
}

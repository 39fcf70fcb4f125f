//! Issue 8, part 5 (the bounded, seeded counterpart of the fuzz targets in `fuzz/`): random FMI
//! call sequences with valid, borderline and invalid arguments through the C ABI of the packed
//! MaglevBridge.so and GroundMotion.so. The interpreter and its invariants are in
//! `fmi_test_harness::sequence`, shared with the libFuzzer targets; here SplitMix64 with
//! fixed seeds chooses the bytes, so a failure reproduces exactly (`RELIABILITY_SEED` and
//! `RELIABILITY_SEQUENCES` override), and the fuzz corpora are replayed without sanitizers.

mod reliability_common;

use fmi_test_harness::file_uri;
use fmi_test_harness::sequence::{self, Model};
use fmi_test_harness::Functions;
use maglev_bridge::splitmix64::SplitMix64;
use maglev_models::{ground_motion, maglev_bridge as bridge};
use reliability_common::*;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// MaglevBridge.so's functions and the interpreter's view of the model.
fn maglev_bridge_fmu() -> (Functions, Model) {
    let iface = bridge::interface(bridge::DEFAULT_SLOTS).unwrap();
    (fmi().functions(), Model::from_interface(&iface, resource_uri()))
}

/// GroundMotion.so's functions and the interpreter's view of the model.
fn ground_motion_fmu() -> (Functions, Model) {
    let iface = ground_motion::interface(0).unwrap();
    let resources = file_uri(&ground_motion_unpacked().join("resources"));
    (ground_motion_fmi().functions(), Model::from_interface(&iface, resources))
}

/// Runs seeded random sequences of 2 KiB each; returns the number of calls.
fn random_sequences(f: &Functions, model: &Model, default_seed: u64) -> usize {
    let env = |n: &str, d: u64| std::env::var(n).ok().and_then(|s| s.parse().ok()).unwrap_or(d);
    let seed = env("RELIABILITY_SEED", default_seed);
    let sequences = env("RELIABILITY_SEQUENCES", 200);
    let start = Instant::now();
    let mut calls = 0;
    for k in 0..sequences {
        let mut random = SplitMix64::new(seed ^ k.wrapping_mul(0x2545_f491_4f6c_dd1d));
        // 2 KiB of choices: a sequence of roughly a hundred calls.
        let bytes: Vec<u8> = (0..256).flat_map(|_| random.next_u64().to_le_bytes()).collect();
        let run = std::panic::catch_unwind(|| unsafe { sequence::run(f, model, &bytes) });
        match run {
            Ok(n) => calls += n,
            Err(panic) => {
                // Keep the failing input for RELIABILITY_INPUT (and for the corpus, once fixed).
                let path =
                    Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("failing-sequence-{seed}-{k}"));
                std::fs::write(&path, &bytes).unwrap();
                eprintln!("sequence {k} of seed {seed} failed; its bytes are in {}", path.display());
                std::panic::resume_unwind(panic);
            }
        }
    }
    println!("{sequences} sequences, {calls} calls in {:.1} s", start.elapsed().as_secs_f64());
    calls
}

/// Replays the corpus `fuzz/corpus/<target>/` (findings are kept there as `regression-*`), or
/// only the file `RELIABILITY_INPUT` when it is set (`SEQUENCE_TRACE=1` prints its calls).
fn replay_corpus(f: &Functions, model: &Model, target: &str) {
    let files: Vec<PathBuf> = match std::env::var_os("RELIABILITY_INPUT") {
        Some(path) => vec![path.into()],
        None => {
            let corpus = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/corpus").join(target);
            std::fs::read_dir(corpus).unwrap().map(|e| e.unwrap().path()).collect()
        }
    };
    assert!(!files.is_empty());
    let regressions = files.iter().filter(|p| p.to_string_lossy().contains("regression-")).count();
    let mut calls = 0;
    for path in &files {
        let bytes = std::fs::read(path).unwrap();
        calls += unsafe { sequence::run(f, model, &bytes) };
    }
    println!("{target}: {} inputs ({regressions} regressions), {calls} calls", files.len());
}

#[test]
fn twenty_thousand_random_calls_keep_every_invariant() {
    let (f, model) = maglev_bridge_fmu();
    let calls = random_sequences(&f, &model, 0x8a61_ee5e);
    assert!(calls >= 20_000 || std::env::var_os("RELIABILITY_SEQUENCES").is_some(), "{calls} calls");
}

#[test]
fn every_fuzz_corpus_input_keeps_every_invariant() {
    let (f, model) = maglev_bridge_fmu();
    replay_corpus(&f, &model, "call_sequence");
}

#[test]
fn ground_motion_keeps_every_invariant_under_random_calls() {
    let (f, model) = ground_motion_fmu();
    let calls = random_sequences(&f, &model, 0x6e0d_5eed);
    assert!(calls >= 20_000 || std::env::var_os("RELIABILITY_SEQUENCES").is_some(), "{calls} calls");
    replay_corpus(&f, &model, "ground_motion_sequence");
}

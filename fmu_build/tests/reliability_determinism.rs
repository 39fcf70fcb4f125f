//! Issue 8, part 3: determinism through the C ABI of the packed MaglevBridge.so. Eight
//! instances on eight threads give bit-identical outputs to the same runs one after the other;
//! FMU state get/set/serialize/deserialize round trips continue bit-identically, in the same
//! instance, in a new instance, and in a new process (this test binary started again, the bytes
//! in a temporary file).

mod reliability_common;

use reliability_common::*;
use std::path::PathBuf;
use std::process::Command;
use std::sync::{Arc, Barrier};

const H: f64 = 0.01;
const STEPS: usize = 400;

/// Run `k`: its own parameters (seed, speed, entry, rule base), ground motion and irregularity.
fn run_k(k: u32) -> Vec<u64> {
    let i = Inst::initialized(&format!("run {k}"), |i| configure(i, k));
    let bits = run(&i, 0, STEPS, H);
    assert!(i.log().is_empty(), "{:?}", i.log());
    bits
}

#[test]
fn eight_instances_on_eight_threads_equal_the_sequential_runs() {
    let _ = fmi();
    let sequential: Vec<Vec<u64>> = (0..8).map(run_k).collect();
    for a in 0..8 {
        for b in a + 1..8 {
            assert_ne!(sequential[a], sequential[b], "runs {a} and {b} must differ to be a test");
        }
    }
    for round in 0..2 {
        let barrier = Arc::new(Barrier::new(8));
        let threads: Vec<_> = (0..8u32)
            .map(|k| {
                let barrier = barrier.clone();
                std::thread::spawn(move || {
                    // Instantiate everywhere first, then run all at once.
                    let i = Inst::initialized(&format!("thread {k}"), |i| configure(i, k));
                    barrier.wait();
                    let bits = run(&i, 0, STEPS, H);
                    assert!(i.log().is_empty(), "{:?}", i.log());
                    bits
                })
            })
            .collect();
        for (k, t) in threads.into_iter().enumerate() {
            let bits = t.join().unwrap();
            assert!(bits == sequential[k], "round {round}: thread {k} differs from its sequential run");
        }
    }
}

/// A new instance set to the serialized state `bytes`.
fn restored(bytes: &[u8]) -> Inst {
    let other = Inst::new("other");
    let (st, d) = other.deserialize(bytes);
    other.ok(st);
    other.set_state(d);
    other.free_state(d);
    other
}

#[test]
fn state_round_trips_continue_bit_identically() {
    let i = Inst::initialized("original", |i| configure(i, 5));
    let head = run(&i, 0, STEPS / 2, H);
    let s = i.get_state();
    let bytes = i.serialize(s);
    let tail = run(&i, STEPS / 2, STEPS / 2, H);
    assert_ne!(head, tail);

    // fmi2SetFMUstate in the same instance.
    i.set_state(s);
    assert!(run(&i, STEPS / 2, STEPS / 2, H) == tail, "set state in the same instance");
    // Serialize -> deserialize -> serialize gives the same bytes.
    let (st, d) = i.deserialize(&bytes);
    i.ok(st);
    assert_eq!(i.serialize(d), bytes);
    // Set, then get again: the same bytes.
    i.set_state(d);
    let again = i.get_state();
    assert_eq!(i.serialize(again), bytes);
    i.free_state(again);
    i.free_state(d);
    i.free_state(s);

    // Into a new instance (state instantiated: the copy carries the layer state too).
    let other = restored(&bytes);
    assert!(run(&other, STEPS / 2, STEPS / 2, H) == tail, "deserialized into a new instance");

    // fmi2GetFMUstate overwriting an existing copy.
    let mut copy = other.get_state();
    run(&other, STEPS, 3, H);
    other.ok(unsafe { (fmi().fmi2GetFMUstate)(other.c, &mut copy) });
    let after = run(&other, STEPS + 3, 3, H);
    other.set_state(copy);
    assert_eq!(run(&other, STEPS + 3, 3, H), after);
    other.free_state(copy);

    // Into a new process: this test binary again, running the helper test below.
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("round-trip-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (state_file, out_file) = (dir.join("state.bin"), dir.join("tail.bin"));
    std::fs::write(&state_file, &bytes).unwrap();
    let _ = std::fs::remove_file(&out_file);
    let output = Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "child_process_continues_a_serialized_state", "--ignored", "--nocapture"])
        .env("RELIABILITY_LIBRARY", library_path())
        .env("RELIABILITY_STATE_IN", &state_file)
        .env("RELIABILITY_TAIL_OUT", &out_file)
        .output()
        .unwrap();
    assert!(output.status.success(), "child failed: {}", String::from_utf8_lossy(&output.stdout));
    let child: Vec<u64> = std::fs::read(&out_file)
        .unwrap()
        .chunks_exact(8)
        .map(|c| u64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    assert_eq!(child.len(), tail.len());
    assert!(child == tail, "the new process continues differently");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn state_round_trips_keep_the_first_order_hold_of_held_inputs() {
    // ground.extrapolateHeldInputs continues a held input at the rate of its last two values:
    // the last value is part of the state, so a restored run continues bit for bit.
    let held = |i: &Inst| {
        configure(i, 5);
        i.ok(i.set_boolean(vr("ground.extrapolateHeldInputs"), true));
    };
    let i = Inst::initialized("held", held);
    let head = run_inputs(&i, 0, STEPS / 2, H, false);
    let s = i.get_state();
    let bytes = i.serialize(s);
    let tail = run_inputs(&i, STEPS / 2, STEPS / 2, H, false);
    i.set_state(s);
    assert!(run_inputs(&i, STEPS / 2, STEPS / 2, H, false) == tail, "set state in the same instance");
    i.free_state(s);
    let other = restored(&bytes);
    assert!(run_inputs(&other, STEPS / 2, STEPS / 2, H, false) == tail, "deserialized into a new instance");
    // The hold changes the run: without it the same held inputs give other outputs.
    let plain = Inst::initialized("plain", |i| configure(i, 5));
    assert!(run_inputs(&plain, 0, STEPS / 2, H, false) != head);
}

/// Helper of the test above, run in a child process: deserializes the state from
/// RELIABILITY_STATE_IN into a fresh instance, continues the run and writes the output bits to
/// RELIABILITY_TAIL_OUT. Does nothing when started without them.
#[test]
#[ignore = "helper: started by state_round_trips_continue_bit_identically in a child process"]
fn child_process_continues_a_serialized_state() {
    let (Some(input), Some(output)) =
        (std::env::var_os("RELIABILITY_STATE_IN"), std::env::var_os("RELIABILITY_TAIL_OUT"))
    else {
        return;
    };
    let bytes = std::fs::read(input).unwrap();
    let i = Inst::new("child");
    let (st, s) = i.deserialize(&bytes);
    i.ok(st);
    i.set_state(s);
    i.free_state(s);
    let tail = run(&i, STEPS / 2, STEPS / 2, H);
    let raw: Vec<u8> = tail.iter().flat_map(|b| b.to_le_bytes()).collect();
    std::fs::write(output, raw).unwrap();
}

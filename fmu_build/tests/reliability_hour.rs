//! Issue 8, part 7: one simulated hour with ground motion and irregularity through the C ABI of
//! the packed MaglevBridge.so, in one go and in pieces with the state serialized, deserialized
//! into a new instance and restored between pieces: identical to the last bit (every output at
//! every communication point). About 3 s in release, so it runs in CI.

mod reliability_common;

use reliability_common::*;
use std::time::Instant;

/// FNV-1a over output bits: a digest of every output at every communication point.
fn digest(h: &mut u64, bits: &[u64]) {
    for b in bits {
        for byte in b.to_le_bytes() {
            *h ^= u64::from(byte);
            *h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

const HOUR: f64 = 3600.0;
const COMM: f64 = 0.05;

/// Runs steps `from..to` of COMM on `i`, folding all outputs into `h`.
fn hour_steps(i: &Inst, from: usize, to: usize, h: &mut u64) {
    for n in from..to {
        let bits = run(i, n, 1, COMM);
        digest(h, &bits);
    }
}

fn hour_instance(name: &str) -> Inst {
    Inst::initialized(name, |i| {
        configure(i, 2);
        i.ok(i.set_real(vr("train.entryTime"), 1.0));
    })
}

#[test]
fn one_simulated_hour_in_pieces_equals_one_go() {
    let steps = (HOUR / COMM).round() as usize;
    let pieces = 6;
    let start = Instant::now();
    let whole = hour_instance("whole");
    let mut h_whole = 0xcbf2_9ce4_8422_2325u64;
    hour_steps(&whole, 0, steps, &mut h_whole);
    let one_go = start.elapsed();
    let outputs = vrs_of(VarType::Real, Some(Causality::Output));
    let final_whole = whole.reals(&outputs);
    assert!(final_whole.iter().all(|x| x.is_finite()));
    // It really ran an hour, the train crossed, and the ground still moves the deck at the end.
    let (st, t) = whole.last_successful_time();
    assert_eq!(st, fmi2OK);
    assert!((t - HOUR).abs() < 1e-9, "ended at {t}");
    assert!(whole.real("train.maxAcceleration") > 0.0);
    let mid = whole.real("bridge.midspanDeflection");
    run(&whole, steps, 20, COMM);
    assert_ne!(mid, whole.real("bridge.midspanDeflection"));

    let start = Instant::now();
    let mut h_pieces = 0xcbf2_9ce4_8422_2325u64;
    let mut current = hour_instance("piece 0");
    for p in 0..pieces {
        let (from, to) = (p * steps / pieces, (p + 1) * steps / pieces);
        hour_steps(&current, from, to, &mut h_pieces);
        if p + 1 < pieces {
            // Save, serialize, and continue in a brand-new instance.
            let s = current.get_state();
            let bytes = current.serialize(s);
            current.free_state(s);
            let next = Inst::new(&format!("piece {}", p + 1));
            let (st, d) = next.deserialize(&bytes);
            next.ok(st);
            next.set_state(d);
            next.free_state(d);
            current = next;
        }
    }
    let in_pieces = start.elapsed();
    let final_pieces = current.reals(&outputs);
    println!(
        "one simulated hour ({steps} steps of {COMM} s): one go {:.1} s, {pieces} pieces {:.1} s wall; \
         max |gap| change {:.3e}; digest {h_whole:016x}",
        one_go.as_secs_f64(),
        in_pieces.as_secs_f64(),
        whole.real("train.maxGap") - whole.real("train.minGap"),
    );
    assert_eq!(
        final_whole.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        final_pieces.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    assert_eq!(h_whole, h_pieces, "some output differed at some communication point");
}

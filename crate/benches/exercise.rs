//! One checklist per animation frame: `evaluate` of each shipped exercise (www/public/exercises/)
//! on its starting design — what the student view calls every frame while a slider moves. The
//! budget is a fraction of a 16 ms frame, next to the panel's own recompute.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use servodyn::exercise::{evaluate, Exercise};

const EXERCISES: [&str; 6] = [
    "lpm-response-time",
    "lpm-influence-resonance",
    "lhmpd-pd2-versus-pid",
    "lhmpd-loss-flow-field",
    "lpm-identify-record",
    "root-locus-gain",
];

fn benches(c: &mut Criterion) {
    for id in EXERCISES {
        let path = format!(
            "{}/../www/public/exercises/{id}.json",
            env!("CARGO_MANIFEST_DIR")
        );
        let text = std::fs::read_to_string(&path).expect("exercise file");
        let exercise = Exercise::from_json(&text).expect("valid exercise");
        let design = exercise.design().clone();
        c.bench_function(&format!("exercise_evaluate_{id}"), |b| {
            b.iter(|| evaluate(black_box(&exercise), black_box(&design)).expect("checklist"))
        });
    }
}

criterion_group!(exercise, benches);
criterion_main!(exercise);

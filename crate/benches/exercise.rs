//! One checklist per animation frame: `evaluate` of each shipped exercise (www/public/exercises/)
//! on its starting design — what the student view calls every frame while a slider moves. The
//! budget is a fraction of a 16 ms frame, next to the panel's own recompute.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use servodyn::exercise::{evaluate, Exercise};

fn benches(c: &mut Criterion) {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../www/public/exercises");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .expect("the exercises folder")
        .map(|entry| entry.expect("a folder entry").path())
        .collect();
    files.sort();
    for path in files {
        let text = std::fs::read_to_string(&path).expect("exercise file");
        let exercise = Exercise::from_json(&text).expect("valid exercise");
        let design = exercise.design().clone();
        c.bench_function(&format!("exercise_evaluate_{}", exercise.id()), |b| {
            b.iter(|| evaluate(black_box(&exercise), black_box(&design)).expect("checklist"))
        });
    }
}

criterion_group!(exercise, benches);
criterion_main!(exercise);

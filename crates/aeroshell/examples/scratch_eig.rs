use aeroshell::eigen::{EigenMethod, EigenOptions, modes};
use aeroshell::laminate::{Laminate, Material};
use aeroshell::mesh::{Boundary, EdgeCondition};
use aeroshell::{Geometry, Model, ModelOptions};
use std::time::Instant;
fn main() {
    let iso = Material::isotropic(10e6, 0.3, 2.5e-4).unwrap();
    let lam = Laminate::single(iso, 0.1).unwrap();
    let reps: usize = std::env::var("REPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    for n in std::env::var("SIZES")
        .map(|s| {
            s.split(",")
                .map(|x| x.parse().unwrap())
                .collect::<Vec<usize>>()
        })
        .unwrap_or(vec![4, 5, 6])
    {
        let t = Instant::now();
        let model = Model::new(
            Geometry::Plate {
                length: 10.0,
                width: 10.0,
            },
            lam.clone(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                nx: Some(n),
                ny: Some(n),
                ..Default::default()
            },
        )
        .unwrap();
        let tm = t.elapsed().as_secs_f64();
        let (k, m) = (model.stiffness(), model.mass());
        for (name, method) in [
            ("dense", EigenMethod::Dense),
            ("sparse", EigenMethod::Sparse),
            ("auto", EigenMethod::Auto),
        ]
        .into_iter()
        .filter(|(n, _)| std::env::var("ONLY").map(|o| o == *n).unwrap_or(true))
        {
            let opts = EigenOptions {
                method,
                ..Default::default()
            };
            let t = Instant::now();
            for _ in 0..reps {
                let _ = modes(k, m, 30, &opts).unwrap();
            }
            println!(
                "{n}x{n} {} dofs model {:.2} ms, {name}: {:.2} ms",
                model.dofs(),
                tm * 1e3,
                t.elapsed().as_secs_f64() / reps as f64 * 1e3
            );
        }
    }
}

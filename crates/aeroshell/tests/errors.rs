//! Bad input at the core's public entry points: one test per error category. Each test
//! asserts the variant and that the message names the key, the value and the rule
//! (`laminate.thickness must be > 0, got -0.1`), never a panic, a NaN or a default.

use super::support::{alu, boron_epoxy};
use aeroshell::eigen::{EigenMethod, EigenOptions};
use aeroshell::flutter::{AeroDamping, Flow, FlutterOptions, min_over_n};
use aeroshell::laminate::{Laminate, Material, Ply};
use aeroshell::mesh::{Boundary, EdgeCondition, Mesh};
use aeroshell::{CircumferentialModel, Error, Geometry, Model, ModelOptions, Result};
use std::fmt::Debug;

/// NaN, +∞ and −∞ with their `Display` spelling.
const NON_FINITE: [(f64, &str); 3] = [
    (f64::NAN, "NaN"),
    (f64::INFINITY, "inf"),
    (f64::NEG_INFINITY, "-inf"),
];

/// Asserts `r` is `Error::Invalid` for `key` with the value spelled `value` and a rule
/// containing `rule`, and that its message is `{key} must be {rule…}, got {value}`.
/// Returns the message.
#[track_caller]
fn invalid<T: Debug>(r: Result<T>, key: &str, value: &str, rule: &str) -> String {
    let e = match r {
        Err(e) => e,
        Ok(v) => panic!("expected {key} = {value} to be refused, got {v:?}"),
    };
    let msg = e.to_string();
    match &e {
        Error::Invalid {
            key: k,
            value: v,
            rule: r,
        } => {
            assert_eq!((k.as_str(), v.as_str()), (key, value), "{msg}");
            assert!(r.contains(rule), "rule of {msg:?} lacks {rule:?}");
            assert_eq!(msg, format!("{key} must be {r}, got {value}"));
        }
        other => panic!("expected Error::Invalid for {key}, got {other:?}"),
    }
    msg
}

/// A model of `geometry` with every edge `edge` and `options`.
fn model(geometry: Geometry, edge: EdgeCondition, options: ModelOptions) -> Result<Model> {
    Model::new(
        geometry,
        Laminate::single(alu(), 0.1).unwrap(),
        Boundary::all(edge),
        options,
    )
}

/// An nx × nx 10 × 10 plate with every edge `edge`.
fn plate(edge: EdgeCondition, nx: usize) -> Model {
    let options = ModelOptions {
        nx: Some(nx),
        ny: Some(nx),
        ..Default::default()
    };
    model(PLATE, edge, options).unwrap()
}

const PLATE: Geometry = Geometry::Plate {
    length: 10.0,
    width: 10.0,
};

const CYLINDER: Geometry = Geometry::Cylinder {
    length: 15.0,
    radius: 8.0,
};

fn cone(semi_vertex_deg: f64) -> Geometry {
    Geometry::Cone {
        length: 20.0,
        radius: 8.0,
        semi_vertex_deg,
    }
}

/// Options of a shell strip with `n` waves on a coarse mesh.
fn strip(n: Option<usize>) -> ModelOptions {
    ModelOptions {
        nx: Some(4),
        ny: Some(2),
        n,
        circumferential: CircumferentialModel::SymmetricStrip,
        ..Default::default()
    }
}

/// The five material inputs with one replaced.
fn material_with(i: usize, v: f64) -> Result<Material> {
    let mut p = [31.0e6, 2.7e6, 0.75e6, 0.28, 0.192e-3];
    p[i] = v;
    Material::new(p[0], p[1], p[2], p[3], p[4])
}

const MATERIAL_KEYS: [&str; 5] = ["e1", "e2", "g12", "nu12", "rho"];

/// A geometry kind's float inputs: (field names, valid values, builder).
type GeometryCase = (
    &'static [&'static str],
    &'static [f64],
    fn(&[f64]) -> Geometry,
);

fn geometries() -> [GeometryCase; 6] {
    [
        (&["length", "width"], &[10.0, 8.0], |v| Geometry::Plate {
            length: v[0],
            width: v[1],
        }),
        (&["length", "width", "radius"], &[10.0, 8.0, 20.0], |v| {
            Geometry::CylindricalPanel {
                length: v[0],
                width: v[1],
                radius: v[2],
            }
        }),
        (&["length", "width", "radius"], &[10.0, 8.0, 20.0], |v| {
            Geometry::SphericalPanel {
                length: v[0],
                width: v[1],
                radius: v[2],
            }
        }),
        (
            &["length", "width", "radius_x", "radius_y"],
            &[10.0, 8.0, 20.0, 30.0],
            |v| Geometry::DoublyCurvedPanel {
                length: v[0],
                width: v[1],
                radius_x: v[2],
                radius_y: v[3],
            },
        ),
        (&["length", "radius"], &[15.0, 8.0], |v| {
            Geometry::Cylinder {
                length: v[0],
                radius: v[1],
            }
        }),
        (
            &["length", "radius", "semi_vertex_deg"],
            &[20.0, 8.0, 5.0],
            |v| Geometry::Cone {
                length: v[0],
                radius: v[1],
                semi_vertex_deg: v[2],
            },
        ),
    ]
}

#[test]
fn non_positive_thickness_moduli_and_density_are_refused() {
    let m = invalid(
        Laminate::single(alu(), -0.1),
        "laminate.thickness",
        "-0.1",
        "> 0",
    );
    assert_eq!(m, "laminate.thickness must be > 0, got -0.1");
    invalid(
        Laminate::single(alu(), 0.0),
        "laminate.thickness",
        "0",
        "> 0",
    );
    invalid(
        Laminate::from_layup(boron_epoxy(), "[0/90]s", -2.0, &[]),
        "laminate.thickness",
        "-2",
        "> 0",
    );
    let ply = |material, thickness| Ply {
        material,
        angle_deg: 0.0,
        thickness,
    };
    invalid(
        Laminate::new(vec![ply(alu(), 0.05), ply(alu(), 0.0)]),
        "laminate.plies[1].thickness",
        "0",
        "> 0",
    );
    for (i, key) in MATERIAL_KEYS.iter().enumerate() {
        if *key == "nu12" {
            continue; // ν12 may be zero or negative; its rule is the next test's.
        }
        for (v, s) in [(0.0, "0"), (-1.0, "-1")] {
            invalid(material_with(i, v), &format!("material.{key}"), s, "> 0");
        }
    }
    invalid(Material::isotropic(0.0, 0.3, 1.0), "material.e", "0", "> 0");
    invalid(
        Material::isotropic(1.0e7, 0.3, -2.5e-4),
        "material.rho",
        "-0.00025",
        "> 0",
    );
    invalid(
        Material::named("materials.al", 1.0e7, 1.0e7, -3.0, 0.3, 1.0),
        "materials.al.g12",
        "-3",
        "> 0",
    );
    // A material built field by field (its fields are public) is checked by the laminate.
    let massless = Material { rho: 0.0, ..alu() };
    invalid(
        Laminate::new(vec![ply(alu(), 0.05), ply(massless, 0.05)]),
        "laminate.plies[1].material.rho",
        "0",
        "> 0",
    );
    invalid(
        Laminate::from_angles(Material { e2: -1.0, ..alu() }, &[0.0, 90.0], 0.1),
        "laminate.plies[0].material.e2",
        "-1",
        "> 0",
    );
}

#[test]
fn poisson_ratio_at_or_above_the_bound_is_refused() {
    // E1/E2 = 0.25: ν12 = 0.5 is on the bound (ν12 ν21 = 1), 0.6 beyond it.
    for (nu, s) in [(0.5, "0.5"), (0.6, "0.6"), (-0.5, "-0.5")] {
        let m = invalid(
            Material::new(1.0e6, 4.0e6, 1.0e5, nu, 1.0),
            "material.nu12",
            s,
            "such that nu12^2 < e1/e2 = 0.250000",
        );
        assert_eq!(
            m,
            format!("material.nu12 must be such that nu12^2 < e1/e2 = 0.250000, got {s}")
        );
    }
    assert!(Material::new(1.0e6, 4.0e6, 1.0e5, 0.49, 1.0).is_ok());
    for (nu, s) in [(1.0, "1"), (-1.0, "-1"), (1.5, "1.5")] {
        invalid(
            Material::isotropic(1.0e7, nu, 1.0),
            "material.nu",
            s,
            "in (-1, 1)",
        );
    }
    // A ply material that breaks the bound is refused by the laminate too.
    // E1/E2 = 11.48 for boron-epoxy: ν12 = 4 is beyond it.
    let bad = Material {
        nu12: 4.0,
        ..boron_epoxy()
    };
    invalid(
        Laminate::single(bad, 0.1),
        "laminate.plies[0].material.nu12",
        "4",
        "such that nu12^2 < e1/e2 = 11.481481",
    );
}

#[test]
fn non_finite_inputs_are_refused_naming_their_key() {
    let opts = || ModelOptions {
        nx: Some(2),
        ny: Some(2),
        n: None,
        ..Default::default()
    };
    for (x, s) in NON_FINITE {
        // Material::new, Material::isotropic.
        for (i, key) in MATERIAL_KEYS.iter().enumerate() {
            invalid(material_with(i, x), &format!("material.{key}"), s, "finite");
        }
        invalid(Material::isotropic(x, 0.3, 1.0), "material.e", s, "finite");
        invalid(
            Material::isotropic(1.0e7, x, 1.0),
            "material.nu",
            s,
            "in (-1, 1)",
        );
        invalid(
            Material::isotropic(1.0e7, 0.3, x),
            "material.rho",
            s,
            "finite",
        );
        // Laminates: ply angle and thickness, angle lists, total thickness.
        let ply = |angle_deg, thickness| Ply {
            material: alu(),
            angle_deg,
            thickness,
        };
        invalid(
            Laminate::new(vec![ply(0.0, 0.1), ply(x, 0.1)]),
            "laminate.plies[1].angle_deg",
            s,
            "finite",
        );
        invalid(
            Laminate::new(vec![ply(0.0, x)]),
            "laminate.plies[0].thickness",
            s,
            "finite",
        );
        invalid(
            Laminate::from_angles(alu(), &[0.0, x, 90.0], 0.1),
            "laminate.angles_deg[1]",
            s,
            "finite",
        );
        invalid(
            Laminate::from_angles(alu(), &[0.0, 90.0], x),
            "laminate.thickness",
            s,
            "finite",
        );
        invalid(
            Laminate::from_layup(alu(), "[0/90]s", x, &[]),
            "laminate.thickness",
            s,
            "finite",
        );
        match Laminate::from_layup(alu(), "[0/±θ]s", 0.1, &[("θ", x)]) {
            Err(e @ Error::Layup { position: 5, .. }) => {
                assert!(e.to_string().contains("non-finite"), "{e}")
            }
            other => panic!("θ = {s}: expected a layup error at character 5, got {other:?}"),
        }
        // Every float of every geometry, through Geometry::surface and Model::new.
        for (fields, valid, build) in geometries() {
            for (i, field) in fields.iter().enumerate() {
                let mut v = valid.to_vec();
                v[i] = x;
                let g = build(&v);
                let key = format!("geometry.{field}");
                let rule = match *field {
                    "semi_vertex_deg" => "in [0, 90)",
                    "radius_x" | "radius_y" => "non-zero (inf for no curvature)",
                    _ => "finite",
                };
                if field.starts_with("radius_") && x.is_infinite() {
                    // Documented: an infinite radius of a doubly curved panel is no curvature.
                    assert!(g.surface().is_ok(), "{g:?}");
                    continue;
                }
                invalid(g.surface().map(drop), &key, s, rule);
                let o = ModelOptions {
                    n: g.is_revolution().then_some(4),
                    ..opts()
                };
                invalid(model(g, EdgeCondition::Clamped, o), &key, s, rule);
            }
        }
        // Mesh::uniform.
        invalid(
            Mesh::uniform(2, 2, x, 0.0, 1.0, false),
            "mesh.l1",
            s,
            "finite",
        );
        invalid(
            Mesh::uniform(2, 2, 1.0, x, 1.0, false),
            "mesh.y0",
            s,
            "finite",
        );
        invalid(
            Mesh::uniform(2, 2, 1.0, 0.0, x, true),
            "mesh.l2",
            s,
            "finite",
        );
        // Flow::validate, directly and through Model::flutter.
        let flows: [(Flow, &str, &str); 6] = [
            (
                Flow {
                    flow_angle_deg: x,
                    ..Default::default()
                },
                "aero.flow_angle_deg",
                "finite",
            ),
            (
                Flow {
                    curvature_mach: Some(x),
                    ..Default::default()
                },
                "aero.mach",
                "> 1",
            ),
            (
                Flow {
                    damping: Some(AeroDamping::Mu(x)),
                    ..Default::default()
                },
                "aero.mu",
                ">= 0",
            ),
            (
                Flow {
                    damping: Some(AeroDamping::MachVelocity {
                        mach: x,
                        velocity: 2.0e4,
                    }),
                    ..Default::default()
                },
                "aero.mach",
                "> sqrt(2)",
            ),
            (
                Flow {
                    damping: Some(AeroDamping::MachVelocity {
                        mach: 2.0,
                        velocity: x,
                    }),
                    ..Default::default()
                },
                "aero.velocity",
                "finite",
            ),
            (
                Flow {
                    damping_ratio: x,
                    ..Default::default()
                },
                "modes.damping_ratio",
                ">= 0",
            ),
        ];
        let small = plate(EdgeCondition::SimplySupported, 2);
        for (flow, key, rule) in flows {
            invalid(flow.validate(), key, s, rule);
            invalid(
                small.flutter(&flow, &FlutterOptions::default()),
                key,
                s,
                rule,
            );
        }
        // The eigen-solver's tolerance (a NaN one would pass every residual check).
        let eig = EigenOptions {
            residual_tolerance: x,
            ..Default::default()
        };
        invalid(
            small.modes(4, &eig),
            "eigen.residual_tolerance",
            s,
            "finite",
        );
    }
}

/// Serialized laminates and materials (serde) are validated as the constructors are:
/// unknown keys, wrong types and values that break a rule are refused.
#[test]
fn serialized_inputs_with_unknown_keys_wrong_types_or_bad_values_are_refused() {
    let text = serde_json::to_string(&Laminate::single(alu(), 0.1).unwrap()).unwrap();
    let back: Laminate = serde_json::from_str(&text).unwrap();
    assert_eq!(back, Laminate::single(alu(), 0.1).unwrap());
    // (what is replaced, by what, what the error says).
    let cases = [
        (
            "\"thickness\":0.1",
            "\"thickness\":-0.1",
            "laminate.plies[0].thickness must be > 0, got -0.1",
        ),
        (
            "\"rho\":0.00025",
            "\"rho\":0.0",
            "material.rho must be > 0, got 0",
        ),
        (
            "\"nu12\":0.3",
            "\"nu12\":1.5",
            "material.nu12 must be such that nu12^2 < e1/e2",
        ),
        (
            "{\"plies\"",
            "{\"colour\":1,\"plies\"",
            "unknown field `colour`",
        ),
        ("\"e1\":", "\"E1\":", "unknown field `E1`"),
        (
            "\"thickness\":0.1",
            "\"thickness\":\"thin\"",
            "invalid type: string \"thin\", expected f64",
        ),
        ("\"angle_deg\":0.0,", "", "missing field `angle_deg`"),
    ];
    for (old, new, needle) in cases {
        let src = text.replacen(old, new, 1);
        assert_ne!(src, text, "{old} not found in {text}");
        let e = serde_json::from_str::<Laminate>(&src)
            .unwrap_err()
            .to_string();
        assert!(e.contains(needle), "{e:?} lacks {needle:?}");
    }
}

#[test]
fn impossible_layup_codes_point_at_the_character() {
    // (code, 1-based position, the character there or "" at the end, what is wrong).
    let cases = [
        ("[0/45x]", 6, "x", "expected '/' or ']'"),
        ("[0//90]", 4, "/", "empty ply"),
        ("[0/90", 6, "", "missing ']'"),
        ("0/90]", 1, "0", "expected '['"),
        ("[0/±x]", 5, "x", "unknown symbol \"x\""),
        ("[0/90]0", 7, "0", "repeat count must be at least 1"),
        ("[0/90]s2", 8, "2", "repeat count must come before 's'"),
        ("[(0/90]", 2, "(", "unclosed '('"),
        ("[0/90)]", 6, ")", "unmatched ')'"),
        ("[]", 2, "]", "empty stack"),
        ("[0/90]x", 7, "x", "unexpected 'x' after the closing ']'"),
        ("[0]10001", 4, "1", "more than 10000 plies"),
    ];
    for (code, position, at, what) in cases {
        let e = Laminate::from_layup(boron_epoxy(), code, 0.1, &[("θ", 30.0)]).unwrap_err();
        let msg = e.to_string();
        let Error::Layup {
            code: c,
            position: p,
            message,
        } = &e
        else {
            panic!("{code}: expected Error::Layup, got {e:?}");
        };
        assert_eq!((c.as_str(), *p), (code, position), "{msg}");
        assert!(message.contains(what), "{msg:?} lacks {what:?}");
        assert_eq!(
            msg,
            format!("layup code \"{code}\": {message} at character {position}")
        );
        let there: String = code.chars().skip(position - 1).take(1).collect();
        assert_eq!(there, at, "{code}: character {position}");
    }
    // Positions count characters, not bytes ('±' and 'θ' are two bytes each).
    match Laminate::from_layup(boron_epoxy(), "[±θ/±θ/±x]", 0.1, &[("θ", 30.0)]) {
        Err(Error::Layup { position: 9, .. }) => {}
        other => panic!("expected a layup error at character 9, got {other:?}"),
    }
}

#[test]
fn zero_mesh_divisions_are_refused() {
    for (nx, ny, key) in [(0, 4, "mesh.nx"), (4, 0, "mesh.ny")] {
        let o = ModelOptions {
            nx: Some(nx),
            ny: Some(ny),
            ..Default::default()
        };
        let m = invalid(model(PLATE, EdgeCondition::Clamped, o), key, "0", ">= 1");
        assert_eq!(m, format!("{key} must be >= 1, got 0"));
        let o = ModelOptions { n: Some(4), ..o };
        invalid(model(CYLINDER, EdgeCondition::Clamped, o), key, "0", ">= 1");
        invalid(
            Mesh::uniform(nx, ny, 1.0, 0.0, 1.0, false),
            key,
            "0",
            ">= 1",
        );
    }
    // A periodic strip needs two elements around.
    let o = ModelOptions {
        circumferential: CircumferentialModel::CyclicStrip,
        ..strip(Some(4))
    };
    let o = ModelOptions { ny: Some(1), ..o };
    invalid(
        model(CYLINDER, EdgeCondition::Clamped, o),
        "mesh.ny",
        "1",
        ">= 2 for a periodic",
    );
    let o = ModelOptions {
        quadrature: Some(1),
        ..strip(None)
    };
    invalid(
        model(PLATE, EdgeCondition::Clamped, o),
        "mesh.quadrature",
        "1",
        "in 2..=12",
    );
}

#[test]
fn shell_wave_number_below_one_is_refused() {
    for g in [CYLINDER, cone(5.0)] {
        let m = invalid(
            model(g, EdgeCondition::SimplySupported, strip(Some(0))),
            "shell.n",
            "0",
            ">= 1",
        );
        assert_eq!(m, "shell.n must be >= 1, got 0");
        invalid(
            model(g, EdgeCondition::SimplySupported, strip(None)),
            "shell.n",
            "none",
            "given (>= 1) for a cylinder or cone strip",
        );
    }
    // A plate has no n: it is refused, not ignored.
    invalid(
        model(PLATE, EdgeCondition::SimplySupported, strip(Some(3))),
        "shell.n",
        "3",
        "absent for a plate or panel",
    );
    let lam = Laminate::single(alu(), 0.1).unwrap();
    let bc = Boundary::all(EdgeCondition::SimplySupported);
    let scan = |g: Geometry, ns: &[usize]| {
        min_over_n(
            g,
            &lam,
            bc,
            strip(None),
            ns,
            &Flow::default(),
            &FlutterOptions::default(),
        )
    };
    invalid(scan(CYLINDER, &[0, 4]), "shell.n", "0", ">= 1");
    invalid(scan(cone(5.0), &[]), "sweep.n", "[]", "a non-empty list");
    invalid(
        scan(PLATE, &[4]),
        "geometry.kind",
        "a plate or panel",
        "a cylinder or cone",
    );
}

#[test]
fn semi_vertex_angle_of_90_degrees_or_more_is_refused() {
    for (deg, s) in [(90.0, "90"), (90.5, "90.5"), (135.0, "135"), (-1.0, "-1")] {
        let m = invalid(
            cone(deg).surface().map(drop),
            "geometry.semi_vertex_deg",
            s,
            "in [0, 90)",
        );
        assert_eq!(
            m,
            format!("geometry.semi_vertex_deg must be in [0, 90), got {s}")
        );
        invalid(
            model(cone(deg), EdgeCondition::SimplySupported, strip(Some(4))),
            "geometry.semi_vertex_deg",
            s,
            "in [0, 90)",
        );
    }
    assert!(cone(0.0).surface().is_ok() && cone(89.9).surface().is_ok());
}

#[test]
fn more_modes_than_dofs_are_refused() {
    let m = plate(EdgeCondition::SimplySupported, 2);
    let n = m.dofs();
    let eig = EigenOptions::default();
    for count in [n + 1, 10 * n, 0] {
        let msg = invalid(
            m.modes(count, &eig),
            "modes.count",
            &count.to_string(),
            &format!("in 1..={n} (the number of free DOFs)"),
        );
        assert_eq!(
            msg,
            format!("modes.count must be in 1..={n} (the number of free DOFs), got {count}")
        );
    }
    assert_eq!(m.modes(n, &eig).unwrap().0.len(), n);
}

/// `Model::flutter` with a fixed mode count above the DOFs silently uses all the DOFs
/// (flutter/mod.rs clamps `opts.modes` to `self.dofs()`); it should refuse as
/// `Model::modes` does.
#[test]
fn flutter_with_more_modes_than_dofs_is_refused() {
    let m = plate(EdgeCondition::SimplySupported, 2);
    let n = m.dofs();
    let opts = FlutterOptions {
        modes: Some(n + 1),
        ..Default::default()
    };
    let e = m.flutter(&Flow::default(), &opts).unwrap_err();
    assert!(
        matches!(&e, Error::Invalid { key, .. } if key == "modes.count")
            && e.to_string().contains(&format!("got {}", n + 1)),
        "{e}"
    );
}

#[test]
fn flutter_on_an_unconstrained_structure_is_refused() {
    let free = plate(EdgeCondition::Free, 3);
    let opts = FlutterOptions {
        modes: Some(12),
        ..Default::default()
    };
    let e = free.flutter(&Flow::default(), &opts).unwrap_err();
    assert_eq!(e, Error::Unconstrained { count: 6 });
    assert_eq!(
        e.to_string(),
        "structure is unconstrained: 6 zero-frequency modes; add boundary conditions"
    );
    // The mode-count loop reports it too.
    let e = free
        .flutter(&Flow::default(), &FlutterOptions::default())
        .unwrap_err();
    assert!(matches!(e, Error::Unconstrained { count: 6 }), "{e:?}");
}

#[test]
fn eigen_non_convergence_is_reported_with_finite_residuals() {
    let m = plate(EdgeCondition::Clamped, 4);
    for method in [EigenMethod::Dense, EigenMethod::Sparse] {
        let eig = EigenOptions {
            method,
            residual_tolerance: 1e-300,
            ..Default::default()
        };
        let e = m.modes(6, &eig).unwrap_err();
        let msg = e.to_string();
        let Error::EigenNotConverged {
            requested,
            converged,
            residual,
        } = e
        else {
            panic!("{method:?}: expected Error::EigenNotConverged, got {e:?}");
        };
        assert_eq!((requested, converged), (6, 0), "{msg}");
        assert!(
            residual.is_finite() && residual > 1e-300 && residual < 1e-5,
            "{method:?}: residual {residual}"
        );
        assert_eq!(
            msg,
            format!(
                "eigen-solver did not converge: 0 of 6 eigenpairs, largest relative residual {residual:.3e}"
            )
        );
        assert!(!msg.contains("NaN"), "{msg}");
        // A flutter search on those modes fails with the same error, not NaN results.
        let opts = FlutterOptions {
            modes: Some(6),
            eigen: eig,
            ..Default::default()
        };
        let f = m.flutter(&Flow::default(), &opts).unwrap_err();
        assert!(
            matches!(f, Error::EigenNotConverged { requested: 6, residual: r, .. } if r.is_finite()),
            "{f:?}"
        );
    }
}

/// The search knobs of `FlutterOptions` other than `beta_max` and `modes` are not checked:
/// `refine_tolerance: NaN` on this plate moves β_cr from 506.26 to 522.90 without an
/// error, and NaN `mode_tolerance`, `trusted_fraction`, `structural_damping_g` or
/// `extend_past_boundary`, or `min_modes > max_modes`, pass silently.
#[test]
fn flutter_search_knobs_must_be_finite() {
    let m = plate(EdgeCondition::SimplySupported, 2);
    let d = FlutterOptions {
        modes: Some(12),
        ..Default::default()
    };
    let nan = f64::NAN;
    for o in [
        FlutterOptions {
            refine_tolerance: nan,
            ..d
        },
        FlutterOptions {
            modes: None,
            mode_tolerance: nan,
            ..d
        },
        FlutterOptions {
            trusted_fraction: nan,
            ..d
        },
        FlutterOptions {
            structural_damping_g: Some(nan),
            ..d
        },
        FlutterOptions {
            extend_past_boundary: Some(nan),
            ..d
        },
    ] {
        let e = m.flutter(&Flow::default(), &o).unwrap_err();
        assert!(
            matches!(e, Error::Invalid { ref value, .. } if value == "NaN"),
            "{e}"
        );
    }
    // Negative damping is no structure's.
    let e = m
        .flutter(
            &Flow::default(),
            &FlutterOptions {
                structural_damping_g: Some(-0.01),
                ..d
            },
        )
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("flutter.structural_damping_g must be >= 0, got -0.01"),
        "{e}"
    );
}

/// Flow at an angle to the generator on a symmetric strip is refused, naming the key,
/// the value and the models that can take it; ψ = 0 and 180° are accepted, and the
/// cyclic strip takes any angle.
#[test]
fn flow_at_an_angle_on_a_symmetric_strip_is_refused() {
    let sym = model(
        CYLINDER,
        EdgeCondition::SimplySupported,
        ModelOptions {
            ny: Some(4),
            ..strip(Some(4))
        },
    )
    .unwrap();
    let opts = FlutterOptions {
        modes: Some(6),
        ..Default::default()
    };
    let flow = |psi: f64| Flow {
        flow_angle_deg: psi,
        ..Default::default()
    };
    let m = invalid(
        sym.flutter(&flow(30.0), &opts),
        "aero.flow_angle_deg",
        "30",
        "0 or 180 on a symmetric_strip shell",
    );
    assert!(m.contains("harmonic_pair"), "{m}");
    assert!(sym.flutter(&flow(0.0), &opts).is_ok());
    assert!(sym.flutter(&flow(180.0), &opts).is_ok());
    let cyc = model(
        CYLINDER,
        EdgeCondition::SimplySupported,
        ModelOptions {
            circumferential: CircumferentialModel::CyclicStrip,
            ny: Some(4),
            ..strip(Some(4))
        },
    )
    .unwrap();
    assert!(cyc.flutter(&flow(30.0), &opts).is_ok());
}

/// A flow angle beyond two turns is refused (a typo; 1e300 was accepted); ±720 and
/// angles within are accepted.
#[test]
fn flow_angle_beyond_two_turns_is_refused() {
    let flow = |psi: f64| Flow {
        flow_angle_deg: psi,
        ..Default::default()
    };
    invalid(
        flow(1000.0).validate(),
        "aero.flow_angle_deg",
        "1000",
        "in [-720, 720] degrees",
    );
    invalid(
        flow(-721.0).validate(),
        "aero.flow_angle_deg",
        "-721",
        "in [-720, 720] degrees",
    );
    for psi in [-720.0, -90.0, 0.0, 45.0, 365.6, 720.0] {
        assert!(flow(psi).validate().is_ok(), "{psi}");
    }
}

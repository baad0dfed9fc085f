//! Expanding `[sweep]` into points: the cartesian product of every swept list, in file
//! order with the last key varying fastest. Each point is the base case with its values set
//! by dotted path and read again, so every rule applies to the swept values.

use super::check::invalid;
use super::{Case, CaseError, MAX_POINTS, SweepAxis, SweepValue, display_key};
use std::collections::HashMap;
use toml::{Table, Value};

/// One analysis of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// Position in sweep order.
    pub index: usize,
    /// The swept values by sweep key (`theta_deg`, `n`, `materials.ortho.e2`, …), in file order.
    pub params: Vec<(String, f64)>,
    /// The base case with these values applied, validated; its `sweep` is `None` (`expected`
    /// is kept).
    pub case: Case,
}

impl Point {
    /// The value of swept key `key` at this point.
    pub fn param(&self, key: &str) -> Option<f64> {
        self.params.iter().find(|(k, _)| k == key).map(|&(_, v)| v)
    }
}

/// The validated points of `case`: one point (no params) without a sweep.
pub fn plan(case: &Case) -> Result<Vec<Point>, CaseError> {
    let mut base = case.clone();
    base.sweep = None;
    let Some(sweep) = &case.sweep else {
        base.validate_point()?;
        return Ok(vec![Point {
            index: 0,
            params: Vec::new(),
            case: base,
        }]);
    };
    sweep.validate(case)?;
    let axes: Vec<(&SweepAxis, Vec<SweepValue>)> = sweep
        .axes
        .iter()
        .map(|a| Ok((a, a.expand()?)))
        .collect::<Result<_, CaseError>>()?;
    let count = axes
        .iter()
        .fold(1u128, |n, (_, v)| n.saturating_mul(v.len() as u128));
    if count > MAX_POINTS as u128 {
        return Err(invalid(
            "sweep",
            format!("{count} points"),
            format!("a product of at most {MAX_POINTS} points"),
        ));
    }
    let count = count as usize;
    // Flow at an angle anywhere in the case: its `harmonic` points on mirror-symmetric
    // walls are all solved as the pair of families ([`Case::circumferential_model`]), so
    // that every flow angle of the sweep sees the same model.
    let off_axis = !aeroshell::model::along_generator(base.aero.flow_angle_deg)
        || axes.iter().any(|(a, values)| {
            a.target() == "aero.flow_angle_deg"
                && values
                    .iter()
                    .any(|v| !aeroshell::model::along_generator(v.as_f64()))
        });
    let table = base.to_table()?;
    // Each value alone first, so that a value the case cannot read is blamed on its key.
    for (axis, values) in &axes {
        for &v in values {
            overridden(&table, &[(axis, v)])?;
        }
    }
    let mut points = Vec::with_capacity(count);
    for index in 0..count {
        let mut rest = index;
        let mut picks: Vec<(&SweepAxis, SweepValue)> = axes
            .iter()
            .rev()
            .map(|(a, vals)| {
                let v = vals[rest % vals.len()];
                rest /= vals.len();
                (*a, v)
            })
            .collect();
        picks.reverse();
        let mut case = overridden(&table, &picks)?;
        let model = case.resolved_model(off_axis);
        if model != case.shell.model() {
            case.shell.circumferential_model = Some(model);
        }
        case.validate_point()?;
        let params = picks
            .iter()
            .map(|(a, v)| (a.key.clone(), v.as_f64()))
            .collect();
        points.push(Point {
            index,
            params,
            case,
        });
    }
    Ok(points)
}

/// Point indices grouped by every swept value except that of `over` (normally the last
/// swept key, [`super::SweepSpec::minimize_over`]), groups in order of first appearance.
pub fn minimize_groups(points: &[Point], over: &str) -> Vec<Vec<usize>> {
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut seen: HashMap<Vec<(&str, u64)>, usize> = HashMap::new();
    for p in points {
        let others = p
            .params
            .iter()
            .filter(|(k, _)| k != over)
            .map(|(k, v)| (k.as_str(), v.to_bits()))
            .collect();
        let g = *seen.entry(others).or_insert_with(|| {
            groups.push(Vec::new());
            groups.len() - 1
        });
        groups[g].push(p.index);
    }
    groups
}

/// `table` with each `(axis, value)` applied, read back as a case (not yet validated).
fn overridden(table: &Table, picks: &[(&SweepAxis, SweepValue)]) -> Result<Case, CaseError> {
    let mut t = table.clone();
    let fail = |axis: &SweepAxis, v: SweepValue, message: String| CaseError::Sweep {
        key: display_key(&axis.key),
        value: v.to_string(),
        message,
    };
    for &(axis, v) in picks {
        if axis.key == "theta_deg"
            && let Some(Value::Table(s)) = t.get_mut("laminate").and_then(|l| l.get_mut("symbols"))
        {
            s.remove("θ");
        }
        set_path(&mut t, axis.target(), v.to_toml()).map_err(|m| fail(axis, v, m))?;
    }
    Value::Table(t).try_into::<Case>().map_err(|e| {
        let &(axis, v) = picks.last().expect("at least one override");
        let mut err = fail(axis, v, e.to_string().trim_end().replace('\n', " "));
        if let (CaseError::Sweep { key, value, .. }, true) = (&mut err, picks.len() > 1) {
            *key = picks
                .iter()
                .map(|(a, _)| display_key(&a.key))
                .collect::<Vec<_>>()
                .join(", ");
            *value = picks
                .iter()
                .map(|(_, v)| v.to_string())
                .collect::<Vec<_>>()
                .join(", ");
        }
        err
    })
}

/// One step of a dotted path: a table key or a list index (`plies[0]`).
#[derive(Debug, PartialEq)]
enum Step<'a> {
    Key(&'a str),
    Index(usize),
}

/// Splits `laminate.plies[1].angle_deg` into steps.
fn steps(path: &str) -> Result<Vec<Step<'_>>, String> {
    let mut out = Vec::new();
    for seg in path.split('.') {
        let (name, mut rest) = seg.split_at(seg.find('[').unwrap_or(seg.len()));
        if name.is_empty() {
            return Err(format!("the path `{path}` has an empty key"));
        }
        out.push(Step::Key(name));
        while !rest.is_empty() {
            let close = rest
                .find(']')
                .ok_or_else(|| format!("unclosed `[` in `{path}`"))?;
            let i = rest[1..close]
                .parse()
                .map_err(|_| format!("bad list index `{}` in `{path}`", &rest[..=close]))?;
            out.push(Step::Index(i));
            rest = &rest[close + 1..];
            if !rest.is_empty() && !rest.starts_with('[') {
                return Err(format!("unexpected `{rest}` in `{path}`"));
            }
        }
    }
    Ok(out)
}

/// Sets the number at dotted `path` in `root`, creating missing tables; the path must not
/// end at a table, list or string.
fn set_path(root: &mut Table, path: &str, value: Value) -> Result<(), String> {
    let steps = steps(path)?;
    let mut doc = Value::Table(std::mem::take(root));
    let r = set_in(&mut doc, &steps, value);
    if let Value::Table(t) = doc {
        *root = t;
    }
    r
}

fn set_in(cur: &mut Value, steps: &[Step<'_>], value: Value) -> Result<(), String> {
    let (first, rest) = steps.split_first().expect("a non-empty path");
    let slot = match (first, cur) {
        (Step::Key(k), Value::Table(t)) if rest.is_empty() && !t.contains_key(*k) => {
            t.insert(k.to_string(), value);
            return Ok(());
        }
        (Step::Key(k), Value::Table(t)) => t
            .entry(k.to_string())
            .or_insert_with(|| Value::Table(Table::new())),
        (Step::Index(i), Value::Array(a)) => {
            let n = a.len();
            a.get_mut(*i)
                .ok_or_else(|| format!("index [{i}] is out of range (the list has {n} entries)"))?
        }
        (Step::Key(k), v) => return Err(format!("`{k}` cannot be set inside a {}", v.type_str())),
        (Step::Index(i), v) => return Err(format!("[{i}] cannot index a {}", v.type_str())),
    };
    if !rest.is_empty() {
        return set_in(slot, rest, value);
    }
    match slot {
        Value::Float(_) => *slot = value.as_integer().map_or(value, |i| Value::Float(i as f64)),
        Value::Integer(_) => *slot = value,
        other => {
            return Err(format!(
                "the value there is a {}, not a number",
                other.type_str()
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::testing::{CONE, PLATE, edit, with_sweep};

    fn cone_with(line: &str) -> Result<Vec<Point>, CaseError> {
        plan(&Case::parse(&edit(CONE, "[sweep]", line))?)
    }

    #[test]
    fn product_in_file_order_last_fastest() {
        let pts = plan(&Case::from_toml_str(CONE).unwrap()).unwrap();
        assert_eq!(pts.len(), 2 * 3 * 4);
        let keys: Vec<&str> = pts[0].params.iter().map(|(k, _)| k.as_str()).collect();
        assert_eq!(keys, ["theta_deg", "geometry.semi_vertex_deg", "n"]);
        let vals = |p: &Point| p.params.iter().map(|&(_, v)| v).collect::<Vec<_>>();
        assert_eq!(vals(&pts[0]), [0.0, 5.0, 9.0]);
        assert_eq!(vals(&pts[1]), [0.0, 5.0, 10.0]);
        assert_eq!(vals(&pts[4]), [0.0, 10.0, 9.0]);
        assert_eq!(vals(&pts[23]), [45.0, 15.0, 12.0]);
        assert!(
            pts.iter()
                .enumerate()
                .all(|(i, p)| p.index == i && p.case.sweep.is_none())
        );
        let p = &pts[23];
        assert_eq!(
            (p.case.shell.n, p.case.geometry.semi_vertex_deg),
            (Some(12), Some(15.0))
        );
        let angles: Vec<f64> = p
            .case
            .laminate()
            .unwrap()
            .plies()
            .iter()
            .map(|p| p.angle_deg)
            .collect();
        assert_eq!(angles[..4], [0.0, 45.0, -45.0, 90.0]);
        assert_eq!(p.param("n"), Some(12.0));
    }

    #[test]
    fn minimize_groups_drop_the_last_key() {
        let pts = plan(&Case::from_toml_str(CONE).unwrap()).unwrap();
        let over = Case::from_toml_str(CONE)
            .unwrap()
            .sweep
            .unwrap()
            .minimize_over()
            .unwrap()
            .to_string();
        let groups = minimize_groups(&pts, &over);
        assert_eq!(groups.len(), 6);
        assert_eq!(groups[0], [0, 1, 2, 3]);
        assert_eq!(groups[5], [20, 21, 22, 23]);
        assert_eq!(minimize_groups(&pts, "theta_deg")[0], [0, 12]);
    }

    #[test]
    fn no_sweep_is_one_point() {
        let c = Case::from_toml_str(PLATE).unwrap();
        let pts = plan(&c).unwrap();
        assert_eq!((pts.len(), pts[0].params.len()), (1, 0));
        assert_eq!(pts[0].case, c);
        let empty = Case::from_toml_str(&with_sweep(PLATE, "")).unwrap();
        assert_eq!(plan(&empty).unwrap().len(), 1);
    }

    #[test]
    fn dotted_overrides() {
        let pts = cone_with("\"materials.ortho.e2\" = [1.0e6, 2e6]").unwrap();
        assert_eq!(pts.len(), 48);
        assert_eq!(pts[0].params[0], ("materials.ortho.e2".to_string(), 1.0e6));
        assert_eq!(pts[47].case.materials["ortho"].e2, 2.0e6);
        let pts = cone_with("materials.ortho.g12 = [1, 2]\naero.mach = [2, 3]").unwrap();
        assert_eq!(pts[0].params[0].0, "materials.ortho.g12");
        assert_eq!(pts[0].params[1].0, "aero.mach");
        assert_eq!(pts.last().unwrap().case.aero.mach, Some(3.0));
        let pts = cone_with("\"mesh.nx\" = \"2..3\"").unwrap();
        assert_eq!(pts.last().unwrap().case.mesh.nx, Some(3));
        let src = with_sweep(
            &edit(PLATE, "layup", "angles_deg = [0, 90, 0]"),
            "\"laminate.angles_deg[1]\" = [30, 60]",
        );
        let pts = plan(&Case::from_toml_str(&src).unwrap()).unwrap();
        assert_eq!(pts[1].case.laminate.angles_deg, Some(vec![0.0, 60.0, 0.0]));
    }

    #[test]
    fn theta_replaces_either_spelling() {
        let src = edit(
            CONE,
            "thickness",
            "thickness = 0.04\n[laminate.symbols]\n\"θ\" = 10.0",
        );
        let c = Case::from_toml_str(&src).unwrap();
        let p = &plan(&c).unwrap()[23];
        assert_eq!(p.case.laminate.symbols.get("theta"), Some(&45.0));
        assert!(!p.case.laminate.symbols.contains_key("θ"));
    }

    #[test]
    fn swept_values_are_validated() {
        let m = cone_with("\"materials.ortho.nu12\" = [0.3, 10]")
            .unwrap_err()
            .to_string();
        assert!(
            m.starts_with("materials.ortho.nu12 must be such that nu12^2 < e1/e2")
                && m.ends_with("got 10"),
            "{m}"
        );
        let m = cone_with("\"geometry.widht\" = [1]")
            .unwrap_err()
            .to_string();
        assert!(
            m.starts_with("sweep.\"geometry.widht\" = 1: unknown field `widht`"),
            "{m}"
        );
        let m = cone_with("\"mesh.nx\" = [2.5]").unwrap_err().to_string();
        assert!(
            m.starts_with("sweep.\"mesh.nx\" = 2.5: invalid type: floating point"),
            "{m}"
        );
        let m = cone_with("\"geometry.kind\" = [1]")
            .unwrap_err()
            .to_string();
        assert_eq!(
            m,
            "sweep.\"geometry.kind\" = 1: the value there is a string, not a number"
        );
        let m = cone_with("\"laminate.layup[0]\" = [1]")
            .unwrap_err()
            .to_string();
        assert_eq!(
            m,
            "sweep.\"laminate.layup[0]\" = 1: [0] cannot index a string"
        );
        let m = cone_with("\"aero.mach\" = [0.9]").unwrap_err().to_string();
        assert_eq!(m, "aero.mach must be > 1 (supersonic), got 0.9");
        let m = cone_with("\"mesh.nx\" = []").unwrap_err().to_string();
        assert_eq!(m, "sweep.\"mesh.nx\" must be a non-empty list, got []");
        let m = cone_with("\"mesh.nx\" = \"4..x\"").unwrap_err().to_string();
        assert!(
            m.starts_with(
                "sweep.\"mesh.nx\" must be a non-empty list or an inclusive integer range"
            ),
            "{m}"
        );
        let m = cone_with("\"geometry.length\" = \"0..99999999\"")
            .unwrap_err()
            .to_string();
        assert!(m.contains("at most"), "{m}");
        let big = "\"mesh.nx\" = \"1..1000\"\n\"mesh.ny\" = \"1..1000\"";
        let m = cone_with(big).unwrap_err().to_string();
        assert_eq!(
            m,
            "sweep must be a product of at most 100000 points, got 24000000 points"
        );
    }

    #[test]
    fn path_steps() {
        assert_eq!(
            steps("a.b[2][3].c").unwrap(),
            [
                Step::Key("a"),
                Step::Key("b"),
                Step::Index(2),
                Step::Index(3),
                Step::Key("c")
            ]
        );
        for bad in ["a..b", "a[1", "a[x]", "a[1]b", "[1]"] {
            assert!(steps(bad).is_err(), "{bad}");
        }
        let mut t: Table = toml::from_str("x = [1.0, 2.0]").unwrap();
        set_path(&mut t, "x[1]", Value::Integer(5)).unwrap();
        assert_eq!(t["x"][1], Value::Float(5.0));
        assert!(
            set_path(&mut t, "x[2]", Value::Integer(5))
                .unwrap_err()
                .contains("out of range")
        );
        set_path(&mut t, "new.deep", Value::Integer(1)).unwrap();
        assert_eq!(t["new"]["deep"], Value::Integer(1));
    }
}

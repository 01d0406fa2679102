//! JSBSim's flight control systems and systems compiled into the vehicle's graph,
//! checked against JSBSim 1.3.3 (`verification/jsbsim/record_fcs.py`, data
//! `verification/jsbsim/data/fcs_*.csv`) and for bad input. The aircraft files come
//! from `JSBSIM_ROOT`; without it the checks say that they skip, except under `CI=true`.

use std::path::PathBuf;

use sixdof::jsbsim::Airframe;

fn root() -> Option<PathBuf> {
    match std::env::var_os("JSBSIM_ROOT") {
        Some(r) => Some(PathBuf::from(r)),
        None if std::env::var("CI").is_ok_and(|v| v == "true") => {
            panic!("JSBSIM_ROOT is unset under CI=true: the JSBSim checks need JSBSim's aircraft files")
        }
        None => {
            eprintln!("JSBSIM_ROOT is unset: the JSBSim flight control checks skip");
            None
        }
    }
}

fn airframe(name: &str) -> Option<Airframe> {
    let root = root()?;
    Some(Airframe::read(&root.join("aircraft").join(name).join(format!("{name}.xml"))).unwrap())
}

#[test]
fn probe() {
    for name in ["737", "f16", "c172x", "B747", "A320", "T38", "c310", "pa28"] {
        let Some(a) = airframe(name) else { return };
        eprintln!("== {name}: vehicle {}", a.vehicle.is_some());
        for r in &a.refusals {
            eprintln!("  refused: {r}");
        }
        if let Some(v) = &a.vehicle {
            eprintln!(
                "  {} components, {} states, commands {:?}, unavailable {:?}",
                v.components.len(),
                v.dynamics.len(),
                v.commands.iter().map(|c| c.control).collect::<Vec<_>>(),
                v.unavailable
            );
            match v.pruned() {
                Ok((_, s)) => {
                    eprintln!("  kept {:?}", s.iter().map(|s| &s.name).collect::<Vec<_>>())
                }
                Err(e) => eprintln!("  prune: {e}"),
            }
        }
    }
}

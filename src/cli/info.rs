//! `flexarm modes`, `impact`, `package`: the model's modes, the impact, the FMU.

use super::args::{HubArg, ParamArgs, check_hub_speed};
use crate::physics::beam::{BeamModel, RotationalMatrices, node_deflections};
use crate::physics::modes::{Hub, modes, modes_at_speed};
use crate::physics::simulator::Simulator;
use std::path::Path;

fn pretty(v: &serde_json::Value) -> Result<(), String> {
    let text = serde_json::to_string_pretty(v).map_err(|e| e.to_string())?;
    super::print(&(text + "\n"))
}

/// The number of modes to compute for `--count`: >= 1, and at most the `available` 2 N of a
/// model of N = `elements` elements, a larger count cut to that with a note on stderr (the
/// rule of `modes` and `campbell`).
pub fn mode_count(count: i64, available: usize, elements: u32) -> Result<usize, String> {
    if count < 1 {
        return Err(format!("--count must be >= 1, got {count}"));
    }
    match usize::try_from(count) {
        Ok(c) if c <= available => Ok(c),
        _ => {
            eprintln!(
                "flexarm: note: --count {count} cut to {available}: the model has {available} \
                 elastic modes, 2 per node of its N = {elements} elements (raise `--set \
                 elements=...` for more)"
            );
            Ok(available)
        }
    }
}

/// `flexarm modes`: the first `count` elastic modes (see [`mode_count`]); with `hub_speed`,
/// the modes at that constant hub speed (rad/s), within the bound of
/// [`super::args::check_hub_speed`].
pub fn cmd_modes(
    hub: HubArg,
    count: i64,
    hub_speed: Option<f64>,
    p: &ParamArgs,
    json: bool,
) -> Result<(), String> {
    let params = p.load(None)?;
    if let Some(omega) = hub_speed {
        check_hub_speed("--hub-speed", omega, &params, false)?;
    }
    let model = BeamModel::new(&params);
    let count = mode_count(count, model.nb(), params.elements)?;
    // `beam0`: index of the first beam DOF in a mode shape (after theta when the hub is free).
    let (hub, name, beam0) = match hub {
        HubArg::Clamped => (Hub::Clamped, "clamped", 0),
        HubArg::Free => (Hub::Free, "free", 1),
    };
    let md = match hub_speed {
        None => modes(&model, hub, count)?,
        Some(omega) => {
            let rotational = RotationalMatrices::new(&params, &model).ok_or(
                "--hub-speed: the rotational terms are derived for the Euler-Bernoulli element \
                 only (shear_deformation is on)",
            )?;
            modes_at_speed(&model, &rotational, hub, omega, count)?
        }
    };
    let hz = |w: &f64| w / (2.0 * std::f64::consts::PI);
    if json {
        let mut v = serde_json::json!({
            "hub": name,
            "elements": params.elements,
            "element": model.element.name(),
            "omega_rad_s": md.omega,
            "frequency_hz": md.omega.iter().map(hz).collect::<Vec<_>>(),
            "shapes": md
                .shapes
                .iter()
                .map(|s| node_deflections(&s[beam0..]).collect::<Vec<_>>())
                .collect::<Vec<_>>(),
        });
        if let Some(omega) = hub_speed {
            v["hub_speed_rad_s"] = serde_json::json!(omega);
        }
        return pretty(&v);
    }
    let speed = hub_speed
        .map(|w| format!(", hub speed {w} rad/s"))
        .unwrap_or_default();
    let mut text = format!(
        "{} elastic modes, hub {name}{speed}, N = {} {} elements\n",
        md.omega.len(),
        params.elements,
        model.element.name()
    );
    text += &format!("{:>4} {:>16} {:>14}\n", "n", "omega (rad/s)", "f (Hz)");
    for (i, w) in md.omega.iter().enumerate() {
        text += &format!("{:>4} {:>16.6} {:>14.6}\n", i + 1, w, hz(w));
    }
    super::print(&text)
}

/// The beam DOFs in the order of `q_b`, `v_b`: deflection w_k (m) and slope slope_k (rad) of
/// node k = 1..N at x = k L / N (node 0 is the hub, clamped to the rigid-body line).
pub fn beam_dofs(elements: u32) -> Vec<String> {
    (1..=elements)
        .flat_map(|k| [format!("w_{k}"), format!("slope_{k}")])
        .collect()
}

/// `flexarm impact`. With v0 = 0 there is no impact: the text says so, the JSON has
/// `"impact": false` and null restitution fields (a restitution needs an impact).
pub fn cmd_impact(v0: Option<f64>, p: &ParamArgs, json: bool) -> Result<(), String> {
    let params = p.load(v0)?;
    let sim = Simulator::new(params).map_err(|e| e.to_string())?;
    let im = sim.impact();
    let struck = im.v0 != 0.0;
    if json {
        let mut v = serde_json::json!({
            "v0_m_s": im.v0,
            "impact_modes": im.modal.len(),
            "contact_time_s": im.contact_time,
            "pulse_duration_s": im.pulse_duration,
            "restitution": im.restitution,
            "restitution_energy_balance": im.restitution_energy_balance,
            "energy_ratio_R": im.energy_ratio,
            "impulse_N_s": im.impulse,
            "tip_deflection_m": im.tip_deflection,
            "tip_deflection_rate_m_s": im.tip_deflection_rate,
            "modal_energy_J": im.modal_energy,
            "sphere_energy_loss_J": im.sphere_energy_loss,
            "modal_coordinates": im.modal.iter().map(|m| m.0).collect::<Vec<_>>(),
            "modal_rates": im.modal.iter().map(|m| m.1).collect::<Vec<_>>(),
            "q_b": im.q_b,
            "v_b": im.v_b,
            "beam_dofs": beam_dofs(sim.params().elements),
        });
        if !struck {
            v["impact"] = false.into();
            for key in ["restitution", "restitution_energy_balance"] {
                v[key] = serde_json::Value::Null;
            }
        }
        return pretty(&v);
    }
    if !struck {
        return super::print(
            "no impact: v0 = 0 m/s, the sphere does not strike the tip (no contact, no \
             restitution; the beam starts at rest)\n",
        );
    }
    let text = format!(
        "impact of the sphere at v0 = {} m/s, {} modes
  Hertz contact time T_MH     {:.6e} s
  pulse duration T            {:.6e} s
  restitution e               {:.6} (energy balance {:.6})
  impulse P                   {:.6e} N s
  tip deflection w(L)         {:.6e} m
  tip deflection rate         {:.6e} m/s
  modal energy                {:.6e} J
  energy lost by the sphere   {:.6e} J
",
        im.v0,
        im.modal.len(),
        im.contact_time,
        im.pulse_duration,
        im.restitution,
        im.restitution_energy_balance,
        im.impulse,
        im.tip_deflection,
        im.tip_deflection_rate,
        im.modal_energy,
        im.sphere_energy_loss
    );
    super::print(&text)
}

/// `flexarm package`.
pub fn cmd_package(
    out: &Path,
    binary: &[String],
    so: Option<&Path>,
    fmi: u8,
    beam: Option<&Path>,
) -> Result<(), String> {
    let exe = std::env::current_exe()
        .map_err(|e| format!("cannot locate the flexarm executable: {e}"))?;
    let binaries = crate::fmi::package::binaries_from_args(binary, so, &exe)?;
    for (_, path) in &binaries {
        if !path.is_file() {
            return Err(format!(
                "{} not found: build it with `cargo build --release` (or pass --binary)",
                path.display()
            ));
        }
    }
    let version = if fmi == 3 {
        crate::fmi::package::FmiVersion::V3
    } else {
        crate::fmi::package::FmiVersion::V2
    };
    crate::fmi::package::write_fmu_with(out, &binaries, version, beam)?;
    let list: Vec<String> = binaries
        .iter()
        .map(|(p, path)| format!("{} {}", p.name(), path.display()))
        .collect();
    eprintln!("wrote {} ({})", out.display(), list.join(", "));
    Ok(())
}

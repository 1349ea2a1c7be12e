//! Runs a fixed number of Newmark steps in one configuration, for profiling with callgrind or
//! perf: `cargo run --release --example step_profile -- <elements> <stuck|slipping> <steps>
//! [banded]` (`banded`: the banded solve even where the model has a modal basis).
//!
//! "stuck" holds the hub (static friction limits +-1e6 N m); "slipping" frees it with zero
//! static and dynamic friction and stick thresholds 0, so it never sticks again.

use flexarm::{Params, Simulator};

/// Parameters of one benchmark configuration.
fn params(elements: u32, slipping: bool) -> Params {
    let mut p = Params {
        elements,
        ..Params::default()
    };
    if slipping {
        p.static_friction_pos = 0.0;
        p.static_friction_neg = 0.0;
        p.dynamic_friction_pos = 0.0;
        p.dynamic_friction_neg = 0.0;
        p.stick_kinetic_energy = 0.0;
        p.stick_hub_speed = 0.0;
    } else {
        p.static_friction_pos = 1e6;
        p.static_friction_neg = -1e6;
    }
    p
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let elements: u32 = args.get(1).map_or(15, |s| s.parse().expect("elements"));
    let slipping = args.get(2).is_some_and(|s| s == "slipping");
    let steps: u64 = args.get(3).map_or(100_000, |s| s.parse().expect("steps"));
    let mut sim = Simulator::new(params(elements, slipping)).expect("valid parameters");
    sim.set_modal_stepping(args.get(4).is_none_or(|s| s != "banded"));
    if !sim.state().q.iter().all(|x| x.is_finite()) {
        // the clamped modes (hence the impact) are not computable at this N (dense eigen
        // solve loses accuracy for large N): start from a static tip deflection of 0.1 mm
        // instead; the cost of a step does not depend on the values
        let model = sim.model();
        let mut q = vec![0.0; model.nb()];
        q[model.tip()] = 1.0;
        model
            .k_bb
            .cholesky()
            .expect("K_BB is SPD")
            .solve_in_place(&mut q);
        let scale = 1e-4 / q[model.tip()];
        q.iter_mut().for_each(|x| *x *= scale);
        let mut s = sim.state().clone();
        s.v = vec![0.0; q.len()];
        s.a = vec![0.0; q.len()];
        s.q = q;
        sim.set_state(s).expect("finite state");
        eprintln!("note: impact state not finite at N = {elements}; static tip deflection used");
    }
    let dt = sim.params().internal_step;
    let t0 = std::time::Instant::now();
    sim.advance(steps as f64 * dt, 0.0).expect("advance");
    let el = t0.elapsed().as_secs_f64();
    let o = sim.outputs();
    let taken = sim.state().steps;
    println!(
        "N={elements} slipping={slipping} steps={} {:.3} Msteps/s stuck={} tip={:e} hub={:e} E+D={:e} E0={:e}",
        taken,
        steps as f64 / el / 1e6,
        o.stuck,
        o.tip_deflection,
        o.hub_angle,
        o.mechanical_energy + o.dissipated_energy - o.motor_work,
        sim.initial_energy()
    );
}

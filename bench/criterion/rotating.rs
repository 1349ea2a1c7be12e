//! Internal steps per second with `rotational_effects` on (`cargo bench --bench rotating`), at
//! N = 15 and 240 elements: hub stuck, hub slipping, and prescribed hub motion, each also
//! with the option off for comparison. One iteration is one `Simulator::advance` over 100
//! internal steps of 1e-4 s.
//!
//! - stuck: static friction limits +-1e4 N m (the clamped beam; the option changes nothing);
//! - slipping: no Coulomb friction and no stick thresholds, after the paper's impact the hub
//!   turns at about 1 rad/s (the full 2N + 1 DOF system with the rotational terms), slowed
//!   by viscous friction over the benchmark's run;
//! - spinning: the same without viscous friction, started at 5 rad/s: the hub keeps its
//!   speed while the beam's vibration decays (a steady spin);
//! - prescribed: the drive accelerates the hub at +-20 rad/s^2 (the sign flips every
//!   iteration) about 5 rad/s, so that the speed, and with it the effective matrix, changes
//!   every step (the spin-up's case); and at the constant speed 5 rad/s.

#[path = "../../tests/common/mod.rs"]
mod common;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use flexarm::{Inputs, Params, Simulator};
use std::hint::black_box;
use std::time::Duration;

/// Internal steps per benchmark iteration.
const STEPS: u64 = 100;

/// The cases: name, parameters, hub acceleration command (rad/s^2) and initial hub speed.
fn cases(elements: u32, rotational_effects: bool) -> Vec<(&'static str, Params, f64, f64)> {
    let with = |p: Params, prescribed_hub_motion: bool| Params {
        elements,
        rotational_effects,
        prescribed_hub_motion,
        ..p
    };
    vec![
        ("stuck", with(common::held_hub(), false), 0.0, 0.0),
        (
            "slipping",
            with(common::frictionless_hub(), false),
            0.0,
            0.0,
        ),
        (
            "spinning",
            with(
                Params {
                    viscous_friction: 0.0,
                    ..common::frictionless_hub()
                },
                false,
            ),
            0.0,
            5.0,
        ),
        (
            "prescribed_accelerating",
            with(Params::default(), true),
            20.0,
            5.0,
        ),
        (
            "prescribed_constant_speed",
            with(Params::default(), true),
            0.0,
            5.0,
        ),
    ]
}

fn steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("rotating_steps");
    group
        .throughput(Throughput::Elements(STEPS))
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for elements in [15u32, 240] {
        for rotational in [true, false] {
            for (name, p, command, speed) in cases(elements, rotational) {
                let mut sim = Simulator::new(p).expect("valid parameters");
                let mut s = sim.state().clone();
                s.theta_dot = speed;
                sim.set_state(s).expect("finite state");
                let mut inputs = Inputs {
                    hub_acceleration_command: command,
                    ..Inputs::default()
                };
                // warm up: breaks away (slipping) and fills the factor caches
                sim.advance_inputs(1e-2, &inputs).expect("advance");
                let h = STEPS as f64 * sim.params().internal_step;
                let option = if rotational { "on" } else { "off" };
                let id = BenchmarkId::new(format!("{name}/{option}"), elements);
                group.bench_function(id, |b| {
                    b.iter(|| {
                        inputs.hub_acceleration_command = -inputs.hub_acceleration_command;
                        sim.advance_inputs(black_box(h), &inputs).expect("advance")
                    })
                });
                assert_eq!(
                    sim.outputs().stuck,
                    name == "stuck",
                    "{name}: configuration"
                );
            }
        }
    }
    group.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);

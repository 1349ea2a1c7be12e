//! Time stepping: the Newmark-beta recurrence on the banded beam block ([`newmark`]) and the
//! same recurrence in clamped modal coordinates ([`modal`]), and its average form with the
//! rotational terms and prescribed hub motion in either representation ([`rotating`]).

pub(crate) mod band_step;
pub mod modal;
pub mod newmark;
pub mod rotating;

//! The Newmark factors, cached per step size.

use super::{SimError, Simulator};
use crate::physics::beam::BeamModel;
use crate::physics::linalg::FactorError;
use crate::physics::step::band_step::BandStepMatrix;
use crate::physics::step::modal::ModalStep;
use crate::physics::step::newmark::{Newmark, RefactorScratch, StepMatrix};

/// The Newmark matrices of one step size in physical coordinates: the planar beam's node-block
/// form or the spatial beam's general band.
#[derive(Clone, Debug)]
pub(super) enum PhysicalStep {
    /// 2x2 node blocks, half-bandwidth 3 (the fused step).
    Nodes(StepMatrix),
    /// A general band (the spatial beam).
    Band(BandStepMatrix),
}

impl PhysicalStep {
    /// Factors `model`'s matrices for step `dt`.
    fn new(nm: &Newmark, model: &BeamModel, dt: f64) -> Result<Self, FactorError> {
        Ok(match model.spatial {
            None => PhysicalStep::Nodes(StepMatrix::new(nm, model, dt)?),
            Some(_) => PhysicalStep::Band(BandStepMatrix::new(nm, model, dt)?),
        })
    }

    /// Refactors in place for `dt` (`scratch`: the node-block form's work space).
    fn refactor(
        &mut self,
        nm: &Newmark,
        model: &BeamModel,
        dt: f64,
        scratch: &mut Option<RefactorScratch>,
    ) -> Result<(), FactorError> {
        match self {
            PhysicalStep::Nodes(m) => {
                let scratch = scratch
                    .as_mut()
                    .expect("the node-block form has its scratch");
                m.refactor(nm, model, dt, scratch)
            }
            PhysicalStep::Band(m) => m.refactor(nm, model, dt),
        }
    }
}

/// Factors of the Newmark effective matrices for one step size.
#[derive(Clone, Debug)]
pub(super) struct StepFactor {
    pub dt: f64,
    /// Stuck: S_BB; slipping: [[M_JJ + gamma dt Fv, M_JB], [M_JB^T, S_BB]] (see
    /// [`StepMatrix`]), factored for `mat_dt`: a slot refactored for a new size with a modal
    /// basis refactors it when a banded step first needs it ([`Simulator::banded_factor`]).
    pub mat: PhysicalStep,
    pub mat_dt: f64,
    /// The same matrices in modal coordinates (when the simulator has a modal basis).
    pub modal: Option<ModalStep>,
}

/// How many step sizes keep their factors (the internal step, a master's last partial step,
/// the partial steps to and from a located event, and variable communication steps).
pub(super) const FACTOR_CACHE: usize = 4;

impl Simulator {
    /// Index into the factor cache for step `dt`, factoring if needed. The cache is filled at
    /// construction (slots other than the internal step's hold no size), and a new size
    /// refactors the oldest slot but the internal step's (slot 0) in place: no allocation.
    pub(super) fn factor(&mut self, dt: f64) -> Result<usize, SimError> {
        if let Some(i) = self
            .factors
            .iter()
            .position(|f| f.dt.to_bits() == dt.to_bits())
        {
            return Ok(i);
        }
        if self.factors.is_empty() {
            let mat = PhysicalStep::new(&self.newmark, &self.model, dt)?;
            let modal = match &self.modal {
                Some(b) => {
                    Some(b.step_matrix(&self.newmark, self.model.m_jj, self.model.fv, dt)?)
                }
                None => None,
            };
            let first = StepFactor {
                dt,
                mat,
                mat_dt: dt,
                modal,
            };
            // the other slots: copies that hold no size until a new one is refactored there
            let empty = StepFactor {
                dt: f64::NAN,
                ..first.clone()
            };
            self.factors = vec![empty; FACTOR_CACHE];
            self.factors[0] = first;
            self.next_slot = 1;
            return Ok(0);
        }
        let i = self.next_slot;
        self.next_slot = if i + 1 == FACTOR_CACHE { 1 } else { i + 1 };
        let f = &mut self.factors[i];
        // unusable until the refactoring succeeds
        f.dt = f64::NAN;
        f.mat_dt = f64::NAN;
        match (&self.modal, f.modal.as_mut()) {
            (Some(b), Some(m)) => {
                b.restep_matrix(&self.newmark, self.model.m_jj, self.model.fv, dt, m)?
            }
            _ => {
                f.mat
                    .refactor(&self.newmark, &self.model, dt, &mut self.refactor_scratch)?;
                f.mat_dt = dt;
            }
        }
        f.dt = dt;
        Ok(i)
    }

    /// [`Simulator::factor`] with the banded matrix factored too (for a banded step).
    pub(super) fn banded_factor(&mut self, dt: f64) -> Result<usize, SimError> {
        let i = self.factor(dt)?;
        let f = &mut self.factors[i];
        if f.mat_dt.to_bits() != dt.to_bits() {
            f.mat
                .refactor(&self.newmark, &self.model, dt, &mut self.refactor_scratch)?;
            f.mat_dt = dt;
        }
        Ok(i)
    }
}

//! A serial chain of revolute joints from URDF, with the core's kinematics and dynamics.
use std::ffi::CStr;
use std::ptr;

use crate::error::{check, Error};
use crate::strings::{c_string, Overrides};
use subtask_sys as sys;

/// A URDF chain (`robots/lwa4d.urdf`, `robots/panda.urdf`, or any serial one). Queries take joint positions q [rad] of
/// length `dof()` and update the model's own workspace, hence `&mut self`.
pub struct Model {
    raw: *mut sys::subtask_model,
    dof: usize,
}

// SAFETY: a model handle may move between threads; it is used by one at a time (&mut).
unsafe impl Send for Model {}

impl Model {
    /// Loads the chain from `base_link` (None: the URDF's root) to `tip_link` (None: the single
    /// leaf). `ErrorKind::File` for a missing or invalid file.
    pub fn load(urdf_path: &str, base_link: Option<&str>, tip_link: Option<&str>) -> Result<Model, Error> {
        let path = c_string(urdf_path, "urdf_path")?;
        let base = base_link.map(|s| c_string(s, "base_link")).transpose()?;
        let tip = tip_link.map(|s| c_string(s, "tip_link")).transpose()?;
        let mut raw = ptr::null_mut();
        // SAFETY: valid C strings (or NULL) and an out pointer; the handle is owned by the Model.
        check(unsafe {
            sys::subtask_model_load(
                path.as_ptr(),
                base.as_ref().map_or(ptr::null(), |s| s.as_ptr()),
                tip.as_ref().map_or(ptr::null(), |s| s.as_ptr()),
                &mut raw,
            )
        })?;
        // SAFETY: a handle the load just made.
        let dof = unsafe { sys::subtask_model_dof(raw) } as usize;
        Ok(Model { raw, dof })
    }

    /// The model of a run config (docs/configuration.md): its robot section's URDF, chain and
    /// tool offset, the model every node of that run uses; `overrides` as --set
    /// ("key.path=value"). `ErrorKind::File` names the file and key of a config that does not read.
    pub fn from_config(config: &str, overrides: &[String]) -> Result<Model, Error> {
        let config = c_string(config, "config")?;
        let sets = Overrides::new(overrides)?;
        let mut raw = ptr::null_mut();
        // SAFETY: a C string and an array of `count` of them that outlive the call, an out pointer.
        check(unsafe { sys::subtask_model_from_config(config.as_ptr(), sets.as_ptr(), sets.count(), &mut raw) })?;
        // SAFETY: a handle the call just made.
        let dof = unsafe { sys::subtask_model_dof(raw) } as usize;
        Ok(Model { raw, dof })
    }

    /// Number of joints n.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Joint names, base to tip.
    pub fn joint_names(&self) -> Vec<String> {
        (0..self.dof)
            .map(|i| {
                // SAFETY: 0 <= i < dof, so the name is a valid C string owned by the model.
                unsafe { CStr::from_ptr(sys::subtask_model_joint_name(self.raw, i as i32)) }
                    .to_string_lossy()
                    .into_owned()
            })
            .collect()
    }

    /// (lower [rad], upper [rad], |qd| bound [rad/s], |tau| bound [N m]) per joint.
    pub fn limits(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        let (mut lo, mut hi, mut vel, mut eff) = (vec![0.0; self.dof], vec![0.0; self.dof], vec![0.0; self.dof], vec![0.0; self.dof]);
        // SAFETY: four buffers of dof values.
        unsafe {
            sys::subtask_model_limits(self.raw, lo.as_mut_ptr(), hi.as_mut_ptr(), vel.as_mut_ptr(), eff.as_mut_ptr())
        };
        (lo, hi, vel, eff)
    }

    pub(crate) fn raw(&self) -> *const sys::subtask_model {
        self.raw
    }

    pub(crate) fn joints(&self, v: &[f64], what: &str) -> Result<(), Error> {
        if v.len() != self.dof {
            return Err(Error::argument(format!("{} has {} values, the model {} joints", what, v.len(), self.dof)));
        }
        Ok(())
    }

    /// p_BE [m]: the origin of the end-effector frame E in B.
    pub fn ee_position(&mut self, q: &[f64]) -> Result<[f64; 3], Error> {
        self.joints(q, "q")?;
        let mut p = [0.0; 3];
        // SAFETY: q has dof values (checked), p has 3.
        check(unsafe { sys::subtask_model_ee_position(self.raw, q.as_ptr(), p.as_mut_ptr()) })?;
        Ok(p)
    }

    /// R_BE, row-major: the axes of E in B.
    pub fn ee_rotation(&mut self, q: &[f64]) -> Result<[f64; 9], Error> {
        self.joints(q, "q")?;
        let mut r = [0.0; 9];
        // SAFETY: q has dof values, r has 9.
        check(unsafe { sys::subtask_model_ee_rotation(self.raw, q.as_ptr(), r.as_mut_ptr()) })?;
        Ok(r)
    }

    /// J_BE, 6 x n row-major: rows 0-2 linear velocity of E [m/rad], rows 3-5 angular velocity.
    pub fn jacobian(&mut self, q: &[f64]) -> Result<Vec<f64>, Error> {
        self.joints(q, "q")?;
        let mut j = vec![0.0; 6 * self.dof];
        // SAFETY: q has dof values, j has 6 dof.
        check(unsafe { sys::subtask_model_jacobian(self.raw, q.as_ptr(), j.as_mut_ptr()) })?;
        Ok(j)
    }

    /// M(q) [kg m^2], n x n row-major.
    pub fn mass_matrix(&mut self, q: &[f64]) -> Result<Vec<f64>, Error> {
        self.joints(q, "q")?;
        let mut m = vec![0.0; self.dof * self.dof];
        // SAFETY: q has dof values, m has dof^2.
        check(unsafe { sys::subtask_model_mass_matrix(self.raw, q.as_ptr(), m.as_mut_ptr()) })?;
        Ok(m)
    }

    /// G(q) [N m]: the torques that hold the arm against gravity.
    pub fn gravity(&mut self, q: &[f64]) -> Result<Vec<f64>, Error> {
        self.joints(q, "q")?;
        let mut g = vec![0.0; self.dof];
        // SAFETY: q and g have dof values.
        check(unsafe { sys::subtask_model_gravity(self.raw, q.as_ptr(), g.as_mut_ptr()) })?;
        Ok(g)
    }

    /// C(q, qd) qd [N m] for qd [rad/s].
    pub fn coriolis(&mut self, q: &[f64], qd: &[f64]) -> Result<Vec<f64>, Error> {
        self.joints(q, "q")?;
        self.joints(qd, "qd")?;
        let mut c = vec![0.0; self.dof];
        // SAFETY: q, qd and c have dof values.
        check(unsafe { sys::subtask_model_coriolis(self.raw, q.as_ptr(), qd.as_ptr(), c.as_mut_ptr()) })?;
        Ok(c)
    }

    /// sqrt(det(Jp Jp^T)) [m^3] of the position rows Jp of J_BE.
    pub fn manipulability(&mut self, q: &[f64]) -> Result<f64, Error> {
        self.joints(q, "q")?;
        let mut w = 0.0;
        // SAFETY: q has dof values.
        check(unsafe { sys::subtask_model_manipulability(self.raw, q.as_ptr(), &mut w) })?;
        Ok(w)
    }
}

impl Model {
    /// A model the C ABI lends for the length of a callback: never freed here.
    ///
    /// # Safety
    /// `raw` is a live handle for as long as the result is used.
    pub(crate) unsafe fn borrowed(raw: *mut sys::subtask_model) -> std::mem::ManuallyDrop<Model> {
        std::mem::ManuallyDrop::new(Model { raw, dof: sys::subtask_model_dof(raw) as usize })
    }
}

impl Drop for Model {
    fn drop(&mut self) {
        // SAFETY: the handle is ours and freed once.
        unsafe { sys::subtask_model_free(self.raw) }
    }
}

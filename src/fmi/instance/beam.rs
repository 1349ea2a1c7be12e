//! The instance's beam: the String parameter `beam_file` (empty: the planar beam of the
//! parameters), where a relative name is looked up (the FMU's resources directory, from
//! fmuResourceLocation or resourcePath), and the loaded beam file with the digest of its
//! bytes, which an FMU state carries so that a restore can be checked against the instance's
//! beam (docs/fmu.md, "The spatial beam").

use super::{Access, Instance, Snapshot, VarType, sim_failure};
use crate::fmi::hash::fnv1a64;
use crate::fmi::logging::{Failure, Status, error};
use crate::physics::params::Params;
use crate::physics::simulator::Simulator;
use crate::physics::spatial::beam_file;
use crate::physics::spatial::mesh::SpatialBeam;
use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};

/// A loaded beam file.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// FNV-1a-64 of the file's bytes, as 16 hex digits: the beam's identity in an FMU state.
    pub digest: String,
    /// The beam it describes.
    pub beam: SpatialBeam,
}

/// The beam an instance simulates: `beam_file` as the master set it and, once loaded, the
/// beam it names.
#[derive(Clone, Debug, Default)]
pub struct BeamChoice {
    /// `beam_file` ("" for the planar beam).
    file: CString,
    /// The beam `file` names, once loaded (never for "").
    loaded: Option<Loaded>,
}

impl BeamChoice {
    /// The choice of `beam_file` = `file`, not loaded yet.
    pub fn named(file: CString) -> Self {
        Self { file, loaded: None }
    }

    /// `beam_file` as set.
    pub fn file(&self) -> &CStr {
        &self.file
    }

    /// Whether this is the planar beam of the parameters.
    pub fn is_planar(&self) -> bool {
        self.file.is_empty()
    }

    /// The spatial beam (None: planar), loaded from `resources` on first use. The message
    /// names the file and the reason.
    pub fn load(&mut self, resources: Option<&Path>) -> Result<Option<&Loaded>, String> {
        if self.is_planar() {
            return Ok(None);
        }
        if self.loaded.is_none() {
            self.loaded = Some(load(&self.file, resources)?);
        }
        Ok(self.loaded.as_ref())
    }

    /// The digest of the loaded beam (None: planar or not loaded).
    pub fn digest(&self) -> Option<&str> {
        self.loaded.as_ref().map(|l| l.digest.as_str())
    }
}

/// Reads `file` (relative names in `resources`) and checks it as a beam file.
fn load(file: &CStr, resources: Option<&Path>) -> Result<Loaded, String> {
    let name = file.to_string_lossy();
    let fail = |why: String| format!("beam_file \"{name}\": {why}");
    let given = Path::new(file.to_str().map_err(|_| fail("is not UTF-8".into()))?);
    let path = if given.is_absolute() {
        given.to_path_buf()
    } else {
        resources
            .ok_or_else(|| {
                fail(
                    "a relative name is looked up in the FMU's resources directory, and the \
                     master gave no usable resource location"
                        .into(),
                )
            })?
            .join(given)
    };
    let bytes = std::fs::read(&path).map_err(|e| fail(format!("{}: {e}", path.display())))?;
    let text = std::str::from_utf8(&bytes)
        .map_err(|e| fail(format!("{}: not UTF-8 ({e})", path.display())))?;
    let beam = beam_file::parse(text).map_err(|e| fail(format!("{}: {e}", path.display())))?;
    Ok(Loaded {
        digest: format!("{:016x}", fnv1a64(&bytes, 0)),
        beam,
    })
}

/// A simulator for `params` and the beam of `beam` (loaded from `resources` on first use);
/// the core refuses parameters whose initial state is not finite (in range one by one but
/// extreme together, e.g. a Hertz stiffness of 1e300), so fmi2ExitInitializationMode refuses
/// them too. A message about the spatial beam names its file.
pub(super) fn checked_simulator(
    params: &Params,
    beam: &mut BeamChoice,
    resources: Option<&Path>,
) -> Result<Simulator, Failure> {
    let name = beam.file().to_string_lossy().into_owned();
    let spatial = beam.load(resources).map_err(error)?;
    Simulator::with_beam(params.clone(), spatial.map(|l| &l.beam)).map_err(|e| match spatial {
        None => sim_failure(e),
        Some(_) => error(format!("beam_file \"{name}\": {e}")),
    })
}

/// The String parameter and the FMU state's beam.
impl Instance {
    /// fmi2GetString: hands the text of each String value reference to `put(index, text)`.
    pub fn get_text(
        &mut self,
        vrs: &[u32],
        mut put: impl FnMut(usize, &CStr),
    ) -> Result<Status, Failure> {
        for (i, &vr) in vrs.iter().enumerate() {
            match Self::variable(vr, VarType::String)?.access {
                Access::BeamFile => put(i, self.beam.file()),
                _ => return Err(error(format!("value reference {vr} is not a String"))),
            }
        }
        Ok(Status::Ok)
    }

    /// fmi2SetString: sets each String value reference to `values[index]`, all or nothing
    /// (the checks of [`Instance::set`]). A new `beam_file` is loaded when the simulator is
    /// next built (fmi2ExitInitializationMode, or an output read before).
    pub fn set_text(&mut self, vrs: &[u32], values: &[&str]) -> Result<Status, Failure> {
        let vars = self.settable(vrs, VarType::String)?;
        let mut beam = None;
        for (var, text) in vars.into_iter().zip(values) {
            let text = CString::new(*text)
                .map_err(|_| error(format!("{} = {text:?} holds a NUL", var.name)))?;
            match var.access {
                Access::BeamFile => beam = Some(text),
                _ => return Err(error(format!("{} is not a String", var.name))),
            }
        }
        if let Some(file) = beam
            && file.as_c_str() != self.beam.file()
        {
            self.beam = BeamChoice::named(file);
            self.sim = None;
        }
        Ok(Status::Ok)
    }

    /// The beam to restore `snap` with: before the simulation the snapshot's `beam_file`
    /// (loaded when the simulator is built); while simulating the instance's own beam, which
    /// must be the one the state was taken with (the same file content, or both planar).
    pub(super) fn beam_of(&mut self, snap: &Snapshot) -> Result<BeamChoice, Failure> {
        if snap.sim_state.is_none() {
            let file = CString::new(snap.beam_file.as_str())
                .map_err(|_| error("the FMU state's beam_file holds a NUL"))?;
            return Ok(if file.as_c_str() == self.beam.file() {
                self.beam.clone()
            } else {
                BeamChoice::named(file)
            });
        }
        let mine = self.beam.load(self.resources.as_deref()).map_err(error)?;
        let mine = mine.map(|l| l.digest.clone());
        if mine != snap.beam {
            let describe = |file: &str, digest: Option<&str>| match digest {
                None => "the planar beam".to_string(),
                Some(d) => format!("beam_file \"{file}\" (content digest {d})"),
            };
            return Err(error(format!(
                "the FMU state was taken with {}, this instance has {}: set beam_file to the \
                 state's beam file (before initialization) to restore it",
                describe(&snap.beam_file, snap.beam.as_deref()),
                describe(&self.beam.file().to_string_lossy(), mine.as_deref())
            )));
        }
        Ok(self.beam.clone())
    }
}

/// The directory of an FMI 2.0 fmuResourceLocation, a `file:` URI (`file:///dir`,
/// `file://localhost/dir`, `file:/dir`; percent-encoded; `file:///C:/dir` on Windows); None
/// for anything else.
pub fn resource_dir_from_uri(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let rest = rest
        .strip_prefix("//localhost")
        .or_else(|| rest.strip_prefix("//"))
        .unwrap_or(rest);
    if !rest.starts_with('/') {
        return None;
    }
    let mut bytes = Vec::with_capacity(rest.len());
    let mut it = rest.bytes();
    while let Some(b) = it.next() {
        if b == b'%' {
            let hex = [it.next()?, it.next()?];
            let hex = std::str::from_utf8(&hex).ok()?;
            bytes.push(u8::from_str_radix(hex, 16).ok()?);
        } else {
            bytes.push(b);
        }
    }
    let path = String::from_utf8(bytes).ok()?;
    // "/C:/dir" names a Windows drive
    let windows_drive = path.len() > 2 && path.as_bytes()[2] == b':';
    Some(PathBuf::from(if windows_drive {
        &path[1..]
    } else {
        &path
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris_give_their_directory() {
        let d = |u: &str| resource_dir_from_uri(u).map(|p| p.to_string_lossy().into_owned());
        assert_eq!(
            d("file:///tmp/a%20b/resources").as_deref(),
            Some("/tmp/a b/resources")
        );
        assert_eq!(d("file:/tmp/r/").as_deref(), Some("/tmp/r/"));
        assert_eq!(d("file://localhost/tmp/r").as_deref(), Some("/tmp/r"));
        assert_eq!(
            d("file:///C:/fmu/resources").as_deref(),
            Some("C:/fmu/resources")
        );
        assert_eq!(d("http://x/r"), None);
        assert_eq!(d("file:///bad%2"), None);
        assert_eq!(d("file://host/r"), None);
    }

    #[test]
    fn a_bad_file_names_itself_and_the_reason() {
        let mut c = BeamChoice::named(c"missing.json".into());
        let e = c.load(Some(Path::new("/nonexistent"))).unwrap_err();
        assert!(
            e.starts_with("beam_file \"missing.json\": /nonexistent/missing.json"),
            "{e}"
        );
        let e = c.load(None).unwrap_err();
        assert!(e.contains("resources directory"), "{e}");
        assert!(BeamChoice::default().load(None).unwrap().is_none());
    }
}

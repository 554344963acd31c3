//! FMU state: in-memory snapshots (fmi2Get/SetFMUstate) and their serialised form.
//!
//! Serialised layout (little endian): magic `FMI2RSST` | format version u32 | GUID length u32 |
//! GUID bytes | payload length u64 | FNV-1a 64 of the payload | bincode payload.
//! The checksum catches corruption before bincode sees the bytes.

use crate::hash::fnv1a_64;
use crate::instance::{Core, State};
use crate::model::Model;
use crate::types::fmi2Status;
use bincode::Options;
use std::collections::HashSet;
use std::ffi::c_void;
use std::marker::PhantomData;

/// One bincode configuration for both directions; the limit bounds what a crafted length
/// field can make the decoder allocate, and trailing bytes are rejected.
fn codec(limit: u64) -> impl Options {
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_limit(limit)
}

pub const MAGIC: [u8; 8] = *b"FMI2RSST";
/// 2: the state carries the record of explicitly set variables (version 1 did not, and
/// cannot be read: which values were set is not recoverable from it).
pub const FORMAT_VERSION: u32 = 2;

/// What an `fmi2FMUstate` points to. `tag` is derived from the model's GUID, so even memory
/// of another model on this layer never reads as a live snapshot of this one.
#[repr(C)]
pub struct Snapshot<M> {
    tag: u64,
    pub core: Core<M>,
}

/// The FMU states an instance handed out and not yet freed. Only these are ever
/// dereferenced (a pointer from another instance or FMU is refused by address, unread), and
/// those still live when the instance is freed are freed with it.
pub struct Snapshots<M> {
    tag: u64,
    live: HashSet<usize>,
    _model: PhantomData<fn() -> M>,
}

impl<M: Model> Snapshots<M> {
    pub fn new(guid: &str) -> Self {
        Snapshots {
            // Never 0, the tag of a freed snapshot.
            tag: fnv1a_64(guid.as_bytes()) | 1,
            live: HashSet::new(),
            _model: PhantomData,
        }
    }

    /// A new snapshot of `core`, owned by this registry until [`Self::free`].
    pub fn create(&mut self, core: Core<M>) -> *mut Snapshot<M> {
        let p = Box::into_raw(Box::new(Snapshot {
            tag: self.tag,
            core,
        }));
        self.live.insert(p as usize);
        p
    }

    /// The live snapshot at `p`, or None when `p` is not one this registry handed out.
    ///
    /// # Safety
    /// No other reference to that snapshot is alive while the result is used.
    pub unsafe fn get<'a>(&self, p: *mut c_void) -> Option<&'a mut Snapshot<M>> {
        if !self.live.contains(&(p as usize)) {
            return None;
        }
        // SAFETY: created by `create` and not yet freed (it is in `live`); exclusivity is
        // the caller's contract.
        let s = unsafe { &mut *p.cast::<Snapshot<M>>() };
        (s.tag == self.tag).then_some(s)
    }

    /// Frees the snapshot at `p`; false when it is not a live one of this registry.
    pub fn free(&mut self, p: *mut c_void) -> bool {
        if !self.live.remove(&(p as usize)) {
            return false;
        }
        // SAFETY: created by `create` (Box::into_raw) and removed from `live` just now, so
        // freed exactly once.
        let mut b = unsafe { Box::from_raw(p.cast::<Snapshot<M>>()) };
        b.tag = 0;
        true
    }

    pub fn len(&self) -> usize {
        self.live.len()
    }

    pub fn is_empty(&self) -> bool {
        self.live.is_empty()
    }
}

impl<M> Drop for Snapshots<M> {
    fn drop(&mut self) {
        for &p in &self.live {
            // SAFETY: every address in `live` came from Box::into_raw in `create` and was not
            // freed since.
            drop(unsafe { Box::from_raw(p as *mut Snapshot<M>) });
        }
    }
}

/// What a deserialised state must satisfy beyond decoding: the glue's own bookkeeping is
/// finite and a state of the state machine that can be restored, and the model accepts its
/// part ([`Model::check_restored`]). A checksum only proves the bytes were not damaged by
/// accident; these checks stop an edited state from hanging, crashing or lying.
pub fn check<M: Model>(core: &Core<M>) -> Result<(), String> {
    let bad = |what: &str| Err(format!("serialised FMU state is invalid: {what}"));
    if matches!(core.state, State::Fatal) {
        return bad("its instance state is Fatal, which nothing can continue from");
    }
    let time = core.model.time();
    for (name, x) in [
        ("model time", time),
        ("start time", core.start_time),
        ("last successful time", core.last_successful_time),
    ] {
        if !x.is_finite() {
            return bad(&format!("{name} {x} is not finite"));
        }
    }
    if core.last_successful_time > time {
        return bad(&format!(
            "last successful time {} is after the model time {time}",
            core.last_successful_time
        ));
    }
    if let Some(t) = core.stop_time {
        if !t.is_finite() {
            return bad(&format!("stop time {t} is not finite"));
        }
    }
    if matches!(
        core.last_step_status,
        fmi2Status::fmi2Pending | fmi2Status::fmi2Fatal
    ) {
        return bad(&format!(
            "last step status {:?} cannot be restored",
            core.last_step_status
        ));
    }
    let initialised = matches!(
        core.state,
        State::StepComplete | State::StepFailed | State::Terminated
    );
    core.model.check_restored(initialised).or_else(|m| bad(&m))
}

pub fn serialize<M: Model>(core: &Core<M>, guid: &str) -> Result<Vec<u8>, String> {
    let payload = codec(u64::MAX)
        .serialize(core)
        .map_err(|e| format!("cannot serialise the FMU state: {e}"))?;
    let guid_len = u32::try_from(guid.len()).map_err(|_| "GUID too long".to_owned())?;
    let mut out = Vec::with_capacity(32 + guid.len() + payload.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&guid_len.to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a_64(&payload).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

/// Reads `n` bytes from the front of `bytes`.
fn take<'a>(bytes: &mut &'a [u8], n: usize, what: &str) -> Result<&'a [u8], String> {
    if bytes.len() < n {
        return Err(format!("serialised FMU state too short (at the {what})"));
    }
    let (head, tail) = bytes.split_at(n);
    *bytes = tail;
    Ok(head)
}

fn take_array<const N: usize>(bytes: &mut &[u8], what: &str) -> Result<[u8; N], String> {
    let mut a = [0; N];
    a.copy_from_slice(take(bytes, N, what)?);
    Ok(a)
}

pub fn deserialize<M: Model>(mut bytes: &[u8], guid: &str) -> Result<Core<M>, String> {
    let rest = &mut bytes;
    if take_array::<8>(rest, "magic")? != MAGIC {
        return Err(
            "serialised FMU state has a bad magic number (not an FMU state of this FMU)".to_owned(),
        );
    }
    let version = u32::from_le_bytes(take_array(rest, "format version")?);
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialised FMU state has format version {version}, this FMU reads only version {FORMAT_VERSION} (save the state again with this FMU)"
        ));
    }
    let guid_len = u32::from_le_bytes(take_array(rest, "GUID length")?) as usize;
    let their_guid = take(rest, guid_len, "GUID")?;
    if their_guid != guid.as_bytes() {
        let theirs = String::from_utf8_lossy(their_guid);
        return Err(format!(
            "serialised FMU state is of GUID {theirs}, this FMU is {guid}"
        ));
    }
    let payload_len = u64::from_le_bytes(take_array(rest, "payload length")?);
    let checksum = u64::from_le_bytes(take_array(rest, "checksum")?);
    if payload_len != rest.len() as u64 {
        return Err(format!(
            "serialised FMU state has {} payload bytes, its header says {payload_len}",
            rest.len()
        ));
    }
    if fnv1a_64(rest) != checksum {
        return Err("serialised FMU state is corrupted (checksum mismatch)".to_owned());
    }
    codec(payload_len)
        .deserialize(rest)
        .map_err(|e| format!("serialised FMU state cannot be decoded: {e}"))
}

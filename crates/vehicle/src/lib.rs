//! Full-vehicle model (see docs/model.md).

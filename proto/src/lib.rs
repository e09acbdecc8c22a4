//! The star.v1 wire contracts: generated gRPC code, the descriptor set served by
//! reflection, and the conversions between wire messages and `star-domain` types.
//!
//! Incoming messages become domain values through `TryFrom`, which validates every field
//! that can be checked without the road network and names the offending field and id.
//! Outgoing values convert with `From`, which cannot fail.

pub mod pb {
    #![allow(clippy::all, missing_debug_implementations)]
    tonic::include_proto!("star.v1");
}

mod convert;
pub mod geo;
mod validate;

pub use validate::IntoStatus;

/// Encoded `FileDescriptorSet` of every star.v1 file, for gRPC reflection.
pub const FILE_DESCRIPTOR_SET: &[u8] =
    include_bytes!(concat!(env!("OUT_DIR"), "/star_descriptor.bin"));

//! Compiles the star.v1 protos with protox (a pure-Rust protobuf compiler), so a fresh
//! machine needs no system `protoc`.
use prost::Message;
use std::path::PathBuf;

const PROTOS: &[&str] = &[
    "proto/star/v1/common.proto",
    "proto/star/v1/dispatcher.proto",
    "proto/star/v1/forecast.proto",
    "proto/star/v1/policy.proto",
    "proto/star/v1/events.proto",
];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    for proto in PROTOS {
        println!("cargo:rerun-if-changed={proto}");
    }
    let descriptors = protox::compile(PROTOS, ["proto"])?;
    let out_dir = PathBuf::from(std::env::var("OUT_DIR")?);
    // Served by gRPC reflection so `grpcurl` can list and call the services.
    std::fs::write(
        out_dir.join("star_descriptor.bin"),
        descriptors.encode_to_vec(),
    )?;
    tonic_prost_build::configure()
        .build_server(true)
        .build_client(true)
        .compile_fds(descriptors)?;
    Ok(())
}

//! End-to-end tests of the `star` binary and the services behind it, one module per concern.
//! They are one test binary (not one per file) so the harness runs them in parallel across
//! concerns and the binary, which links libtorch, is linked once.
mod calibration;
mod checkpoints;
mod cli;
mod common;
mod dashboard;
mod distributed;
mod forecast;
mod loadtest;
mod reference;
mod scenarios;
mod services;
mod sim;
mod slurm;
mod train;

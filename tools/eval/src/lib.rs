//! Policy evaluations, as `star eval` runs them: every fleet size × policy × seed on one
//! scenario ([`sweep`]), recorded per run and resumable, then the paper's Table 3 and Table 6
//! analogues and the paired differences against baselines ([`tables`], on [`stats`]) and their
//! charts ([`charts`], drawn with the shared [`plot`] helpers). The policy entries a sweep
//! accepts are parsed in [`entries`]; [`robustness`] pairs every policy of finished sweeps with
//! `none`, cell by cell, against the bar of a policy safe outside its training conditions;
//! [`moves`] prices the moves, [`duties`] splits CO2 per passenger by duty and [`by_interval`]
//! follows both through the run, half hour by half hour, [`attention`] correlates STAR's
//! attention weights with congestion and distance, all on the finished runs of an eval folder as [`eval_dir`] reads it; [`frontier`] draws one policy of
//! several evals on one CO2–service chart; [`compare`] tells whether two eval folders hold the
//! same runs; [`learning`] plots one column of several learning curves; [`worlds`] sets the same policies side
//! by side across the worlds (idle mode × scenario) an experiment ran them in; [`speeds`] checks
//! bare SUMO runs' traffic speed half hour by half hour against a measured street speed. The binary only turns flags into a
//! [`sweep::SweepPlan`] and says how one run is simulated.
pub mod attention;
pub mod by_interval;
pub mod charts;
pub mod compare;
pub mod duties;
pub mod entries;
pub mod error;
pub mod eval_dir;
pub mod frontier;
pub mod learning;
pub mod moves;
pub mod plot;
pub mod robustness;
pub mod speeds;
pub mod stats;
pub mod sweep;
pub mod tables;
pub mod worlds;

pub use error::ReportError;
pub use stats::{Paired, ci95_half_width, mean_std, t_975};

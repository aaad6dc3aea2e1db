//! The library's unit tests: one file per module of `src/`, named after its path.

mod cli_bench;
mod cli_checkpoint;
mod cli_output_folder;
mod cli_run;
mod data;
mod expr;
mod format;
mod plot;
mod scenes_error_norms;
mod scenes_load;
mod scenes_shapes;
mod study_analysis;
mod study_axis;
mod study_case;
mod study_findings;
mod study_plan;
mod study_record;
mod study_runner;
mod study_summary;

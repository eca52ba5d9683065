//! examples/slurm without a scheduler: the array tasks' command (`shard.sh`, with
//! SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT set as Slurm sets them for
//! `--array=1-N`) and the dependent job's command (`merge.sh`) run locally; the merged
//! dataset must equal a single-machine run byte for byte. The quick subset on the hidden
//! synthetic runner keeps it to seconds.

use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_curvebridge");

fn run(cmd: &mut Command) {
    let out = cmd.output().expect("spawn");
    assert!(
        out.status.success(),
        "{cmd:?}: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

fn script(name: &str, out: &Path) -> Command {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut c = Command::new("bash");
    c.arg(root.join("examples/slurm").join(name))
        .current_dir(root)
        .env("CURVEBRIDGE", BIN)
        .env("OUT", out)
        .env("STUDY_ARGS", "--quick --synthetic")
        .env("MERGE_ARGS", "--no-learn");
    c
}

#[test]
fn slurm_array_shards_and_merge_equal_a_single_machine_run() {
    let tmp = tempfile::tempdir().unwrap();
    let single = tmp.path().join("single");
    run(Command::new(BIN)
        .args(["study", "--quick", "--synthetic", "--no-learn", "--out"])
        .arg(&single));
    let array = tmp.path().join("array");
    let n = 3;
    for k in 1..=n {
        run(script("shard.sh", &array)
            .env("SLURM_ARRAY_TASK_ID", k.to_string())
            .env("SLURM_ARRAY_TASK_COUNT", n.to_string()));
    }
    run(&mut script("merge.sh", &array));
    let read = |p: &Path| std::fs::read_to_string(p.join("dataset.csv")).unwrap();
    let merged = read(&array.join("study"));
    assert!(merged.lines().count() > 1, "empty merged dataset");
    assert_eq!(merged, read(&single));
}

#[test]
fn slurm_shard_without_array_variables_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let out = script("shard.sh", tmp.path())
        .env_remove("SLURM_ARRAY_TASK_ID")
        .env_remove("SLURM_ARRAY_TASK_COUNT")
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("SLURM_ARRAY_TASK_ID"));
}

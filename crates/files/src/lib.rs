//! Files written whole: a hidden partial beside the target, renamed into place, so no reader
//! ever sees half a file (checkpoints, calibrations, cached scenario files); and checkpoint
//! stems whose dots are kept. No dependency beyond `thiserror`, so the learning library and
//! the services share it without pulling in a server stack.
use std::path::{Path, PathBuf};

/// `stem` with `.extension` appended to its whole file name: a checkpoint stem such as
/// `models/star@eco-0.25` keeps its dots (`Path::with_extension` would make it `star@eco-0.json`).
pub fn stem_file(stem: &Path, extension: &str) -> PathBuf {
    let mut name = stem.as_os_str().to_owned();
    name.push(".");
    name.push(extension);
    PathBuf::from(name)
}

/// A file that could not be written into place.
#[derive(Debug, thiserror::Error)]
#[error("{}: {message}", file.display())]
pub struct WriteError {
    pub file: PathBuf,
    pub message: String,
}

/// Writes `path` by having `write` fill a hidden partial file beside it
/// (`.STEM.partialPID-N.EXT`, N counting this process's writes: same extension, for writers
/// that pick a format from it), then renaming it into place, so that no reader —
/// a hot-reloading service above all — ever sees a half-written file, and two processes or two
/// threads writing the same file do not mix (each renames its own partial; the last wins). Creates the parent
/// directory. `write`'s own errors come back as they are (the partial file removed); the
/// directory and the rename fail as a [`WriteError`]. A checkpoint writes its watched
/// metadata file last.
pub fn write_by_rename<E: From<WriteError>>(
    path: &Path,
    write: impl FnOnce(&Path) -> Result<(), E>,
) -> Result<(), E> {
    let error = |file: &Path, message: String| WriteError {
        file: file.to_owned(),
        message,
    };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| error(dir, format!("cannot create: {e}")))?;
    }
    let stem = path
        .file_stem()
        .map_or_else(|| "file".into(), |n| n.to_string_lossy().into_owned());
    let extension = path
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    // Threads of one process (`star eval --jobs`) generating the same cached file need
    // partials of their own: with one per process, one thread's rename took the other's.
    static WRITES: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = WRITES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let partial = path.with_file_name(format!(
        ".{stem}.partial{}-{n}{extension}",
        std::process::id()
    ));
    if let Err(e) = write(&partial) {
        let _ = std::fs::remove_file(&partial);
        return Err(e);
    }
    std::fs::rename(&partial, path)
        .map_err(|e| error(path, format!("cannot move into place: {e}")).into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_appears_whole_or_not_at_all() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sub").join("model.json");
        write_by_rename(&path, |p| {
            assert_eq!(
                p.extension().unwrap(),
                "json",
                "the partial keeps the extension"
            );
            assert!(!path.exists(), "nothing in place while writing");
            std::fs::write(p, "{}").map_err(|e| WriteError {
                file: p.to_owned(),
                message: e.to_string(),
            })
        })
        .unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "{}");

        let failed = write_by_rename(&path, |p| {
            std::fs::write(p, "half").unwrap();
            Err(WriteError {
                file: p.to_owned(),
                message: "disk full".into(),
            })
        })
        .unwrap_err();
        assert!(failed.to_string().contains("disk full"), "{failed}");
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "{}",
            "the old file stays"
        );
        let left: Vec<_> = std::fs::read_dir(path.parent().unwrap()).unwrap().collect();
        assert_eq!(left.len(), 1, "no partial file is left behind");
    }

    #[test]
    fn threads_writing_the_same_file_each_move_their_own_into_place() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("day09.person.xml");
        let barrier = std::sync::Barrier::new(4);
        std::thread::scope(|scope| {
            for t in 0..4 {
                let (path, barrier) = (&path, &barrier);
                scope.spawn(move || {
                    write_by_rename(path, |p| {
                        std::fs::write(p, format!("writer {t}\n").repeat(1000)).unwrap();
                        // Every writer has its partial on disk before any renames.
                        barrier.wait();
                        Ok::<_, WriteError>(())
                    })
                    .unwrap();
                });
            }
        });
        let text = std::fs::read_to_string(&path).unwrap();
        let first = text.lines().next().unwrap().to_owned();
        assert!(text.lines().all(|l| l == first), "one writer's whole file");
        let left = std::fs::read_dir(dir.path()).unwrap().count();
        assert_eq!(left, 1, "no partial file is left behind");
    }
}

#[cfg(test)]
mod stem_tests {
    #[test]
    fn a_stem_keeps_its_dots() {
        let p = super::stem_file(std::path::Path::new("models/star@eco-0.25"), "json");
        assert_eq!(p, std::path::Path::new("models/star@eco-0.25.json"));
        let p = super::stem_file(std::path::Path::new("out/policy"), "critic.safetensors");
        assert_eq!(p, std::path::Path::new("out/policy.critic.safetensors"));
    }
}

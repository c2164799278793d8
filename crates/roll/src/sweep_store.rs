//! Resumable, streamed results of a long sweep: a JSON-lines file whose first
//! line is the sweep's configuration and every further line one finished
//! result, appended and flushed as it comes.
//!
//! Reopening a file with the same configuration returns the results already
//! there, so a stopped sweep skips them; a different configuration is an
//! error (never a silent mix). A last line cut short by a crash is dropped.

use crate::error::{Result, RollError};
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Write};
use std::marker::PhantomData;
use std::path::{Path, PathBuf};

/// An open results file of records `T`.
#[derive(Debug)]
pub struct SweepStore<T> {
    path: PathBuf,
    file: File,
    _records: PhantomData<T>,
}

fn io_err(path: &Path, e: impl std::fmt::Display) -> RollError {
    RollError::Io {
        path: path.display().to_string(),
        reason: e.to_string(),
    }
}

impl<T: Serialize + DeserializeOwned> SweepStore<T> {
    /// Opens (or creates) `path` for a sweep described by `config`, returning
    /// the store and the records already finished.
    pub fn open(path: &Path, config: &impl Serialize) -> Result<(Self, Vec<T>)> {
        let header = serde_json::to_string(&serde_json::json!({ "capsize_sweep": config }))
            .map_err(|e| io_err(path, e))?;
        let mut records = Vec::new();
        let exists = path.metadata().map(|m| m.len() > 0).unwrap_or(false);
        if exists {
            let f = File::open(path).map_err(|e| io_err(path, e))?;
            let mut lines: Vec<String> = Vec::new();
            for line in BufReader::new(f).lines() {
                lines.push(line.map_err(|e| io_err(path, e))?);
            }
            let bytes = std::fs::read(path).map_err(|e| io_err(path, e))?;
            let complete_last = bytes.last() == Some(&b'\n');
            if lines.first().map(String::as_str) != Some(header.as_str()) {
                return Err(io_err(
                    path,
                    "it holds a sweep with another configuration; remove it or choose another file",
                ));
            }
            let mut good_len = header.len() + 1;
            let n = lines.len();
            for (k, line) in lines.iter().enumerate().skip(1) {
                match serde_json::from_str::<T>(line) {
                    Ok(r) => {
                        records.push(r);
                        good_len += line.len() + 1;
                    }
                    Err(_) if k == n - 1 && !complete_last => break,
                    Err(e) => return Err(io_err(path, format!("line {}: {e}", k + 1))),
                }
            }
            let file = OpenOptions::new()
                .write(true)
                .open(path)
                .map_err(|e| io_err(path, e))?;
            file.set_len(good_len as u64).map_err(|e| io_err(path, e))?;
            let mut store = Self {
                path: path.to_path_buf(),
                file,
                _records: PhantomData,
            };
            use std::io::Seek;
            store
                .file
                .seek(std::io::SeekFrom::End(0))
                .map_err(|e| io_err(path, e))?;
            return Ok((store, records));
        }
        let mut file = File::create(path).map_err(|e| io_err(path, e))?;
        file.write_all(header.as_bytes())
            .and_then(|()| file.write_all(b"\n"))
            .and_then(|()| file.sync_data())
            .map_err(|e| io_err(path, e))?;
        Ok((
            Self {
                path: path.to_path_buf(),
                file,
                _records: PhantomData,
            },
            records,
        ))
    }

    /// The line `record` is stored as (without its newline).
    pub fn line(record: &T) -> Result<String> {
        serde_json::to_string(record).map_err(|e| RollError::InvalidParameter {
            name: "record",
            reason: e.to_string(),
        })
    }

    /// Appends one record and flushes it to disk.
    pub fn append(&mut self, record: &T) -> Result<()> {
        let mut line = Self::line(record)?;
        line.push('\n');
        self.file
            .write_all(line.as_bytes())
            .and_then(|()| self.file.sync_data())
            .map_err(|e| io_err(&self.path, e))
    }

    /// The file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let p =
            std::env::temp_dir().join(format!("capsize_store_{}_{name}.jsonl", std::process::id()));
        let _ = std::fs::remove_file(&p);
        p
    }

    #[test]
    fn resumes_and_drops_a_cut_line() {
        let p = tmp("resume");
        let cfg = serde_json::json!({ "omega": 0.85, "f": [0.0, 0.1] });
        {
            let (mut s, done) = SweepStore::<(usize, f64)>::open(&p, &cfg).unwrap();
            assert!(done.is_empty());
            s.append(&(0, 0.5)).unwrap();
            s.append(&(1, 0.25)).unwrap();
        }
        // A crash in the middle of a line.
        let mut f = OpenOptions::new().append(true).open(&p).unwrap();
        f.write_all(b"[2, 0.1").unwrap();
        drop(f);
        {
            let (mut s, done) = SweepStore::<(usize, f64)>::open(&p, &cfg).unwrap();
            assert_eq!(done, vec![(0, 0.5), (1, 0.25)]);
            s.append(&(2, 0.125)).unwrap();
        }
        let (_, done) = SweepStore::<(usize, f64)>::open(&p, &cfg).unwrap();
        assert_eq!(done.len(), 3);
        let other = serde_json::json!({ "omega": 0.9 });
        assert!(matches!(
            SweepStore::<(usize, f64)>::open(&p, &other),
            Err(RollError::Io { .. })
        ));
        let _ = std::fs::remove_file(&p);
        assert!(
            SweepStore::<(usize, f64)>::open(Path::new("/nonexistent/dir/x.jsonl"), &cfg).is_err()
        );
    }
}

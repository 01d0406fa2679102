//! Reading the user's files (aircraft, derivatives and input tables) with a size cap, so
//! that a wrong path (`/dev/zero`, a named pipe, a huge log) gives an error instead of
//! exhausting memory or waiting forever; and the memory a large sweep may take.

use std::io::{Error, ErrorKind, Read};
use std::path::Path;

/// The largest file read, bytes (16 MiB): the largest aircraft file or input table a
/// person writes is a few hundred kilobytes.
pub const MAX_FILE_SIZE: u64 = 16 * 1024 * 1024;

/// The memory available to the program, bytes: `MemAvailable` of `/proc/meminfo` where
/// there is one, else 4 GiB. What a sweep checks its table against before it starts.
pub fn available_memory() -> f64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|text| {
            text.lines()
                .find_map(|l| l.strip_prefix("MemAvailable:"))
                .and_then(|l| l.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        })
        .map_or(4.0 * 1024f64.powi(3), |kb| kb * 1024.0)
}

/// The text of a regular file of at most [`MAX_FILE_SIZE`] bytes. A device, a pipe or
/// a directory is refused before it is opened (opening a named pipe waits for a
/// writer), and the read stops one byte past the cap.
pub fn read_capped(path: &Path) -> Result<String, Error> {
    if !std::fs::metadata(path)?.is_file() {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            "not a regular file (a device, pipe or directory)",
        ));
    }
    let mut text = String::new();
    std::fs::File::open(path)?
        .take(MAX_FILE_SIZE + 1)
        .read_to_string(&mut text)?;
    if text.len() as u64 > MAX_FILE_SIZE {
        return Err(Error::new(
            ErrorKind::FileTooLarge,
            format!(
                "larger than {} MiB, the limit on files read",
                MAX_FILE_SIZE >> 20
            ),
        ));
    }
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn a_device_is_refused_without_reading_it() {
        let e = read_capped(Path::new("/dev/zero")).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::InvalidInput);
    }

    #[test]
    fn a_file_past_the_cap_is_refused_and_one_at_it_is_read() {
        let dir = std::env::temp_dir().join(format!("sixdof-io-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("big.txt");
        let at_cap = vec![b'#'; MAX_FILE_SIZE as usize];
        std::fs::write(&path, &at_cap).unwrap();
        assert_eq!(read_capped(&path).unwrap().len() as u64, MAX_FILE_SIZE);
        std::fs::write(&path, [at_cap.as_slice(), b"#"].concat()).unwrap();
        assert_eq!(
            read_capped(&path).unwrap_err().kind(),
            ErrorKind::FileTooLarge
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

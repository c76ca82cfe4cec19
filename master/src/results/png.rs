//! PNG line plots without text (no font is needed): white background, a frame, a dashed zero
//! line, a 5 × 4 grid, one coloured polyline per signal. The axes' ranges and the signal order go
//! into `summary.json` (`figures`), which is where a reader finds what the picture shows.
//! The PNG encoder deflates the scanlines with flate2 at its best level (deterministic: same image,
//! same bytes); a 1200 × 600 plot is a few kB instead of 2 MB raw.

use std::io::Write;
use std::path::Path;

/// Colours of successive signals (RGB).
const PALETTE: [[u8; 3]; 8] = [
    [31, 119, 180],
    [214, 39, 40],
    [44, 160, 44],
    [255, 127, 14],
    [148, 103, 189],
    [140, 86, 75],
    [227, 119, 194],
    [23, 190, 207],
];

/// One figure: a time axis and signals sampled on it.
pub struct Plot<'a> {
    pub width: usize,
    pub height: usize,
    pub t: &'a [f64],
    pub series: Vec<&'a [f64]>,
}

/// Axis ranges used: (t_min, t_max, y_min, y_max).
pub type Ranges = (f64, f64, f64, f64);

struct Canvas {
    w: usize,
    h: usize,
    px: Vec<u8>,
}

impl Canvas {
    fn set(&mut self, x: i64, y: i64, c: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as usize) < self.w && (y as usize) < self.h {
            let i = 3 * (y as usize * self.w + x as usize);
            self.px[i..i + 3].copy_from_slice(&c);
        }
    }

    /// Bresenham line.
    fn line(&mut self, (mut x0, mut y0): (i64, i64), (x1, y1): (i64, i64), c: [u8; 3]) {
        let (dx, dy) = ((x1 - x0).abs(), -(y1 - y0).abs());
        let (sx, sy) = (if x0 < x1 { 1 } else { -1 }, if y0 < y1 { 1 } else { -1 });
        let mut err = dx + dy;
        loop {
            self.set(x0, y0, c);
            if x0 == x1 && y0 == y1 {
                break;
            }
            let e2 = 2 * err;
            if e2 >= dy {
                err += dy;
                x0 += sx;
            }
            if e2 <= dx {
                err += dx;
                y0 += sy;
            }
        }
    }
}

impl Plot<'_> {
    /// Draw and write `path`; returns the axis ranges.
    pub fn write(&self, path: &Path) -> std::io::Result<Ranges> {
        let (w, h) = (self.width.max(64), self.height.max(48));
        let mut cv = Canvas {
            w,
            h,
            px: vec![255; 3 * w * h],
        };
        let finite = |v: &&f64| v.is_finite();
        let t0 = self
            .t
            .iter()
            .copied()
            .find(|v| v.is_finite())
            .unwrap_or(0.0);
        let t1 = self
            .t
            .iter()
            .rev()
            .copied()
            .find(|v| v.is_finite())
            .unwrap_or(1.0);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for s in &self.series {
            for &v in s.iter().filter(finite) {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        if !lo.is_finite() {
            (lo, hi) = (-1.0, 1.0);
        }
        // Symmetric about zero when the signal changes sign, with a 5 % margin.
        if lo < 0.0 && hi > 0.0 {
            let m = lo.abs().max(hi);
            (lo, hi) = (-m, m);
        }
        if hi - lo <= 0.0 {
            (lo, hi) = (lo - 1.0, hi + 1.0);
        }
        let pad = 0.05 * (hi - lo);
        let (lo, hi) = (lo - pad, hi + pad);
        let (tspan, t1) = if t1 > t0 {
            (t1 - t0, t1)
        } else {
            (1.0, t0 + 1.0)
        };
        let (l, r, top, bot) = (8i64, w as i64 - 9, 8i64, h as i64 - 9);
        let xmap = |t: f64| l + (((t - t0) / tspan) * (r - l) as f64).round() as i64;
        let ymap = |v: f64| bot - (((v - lo) / (hi - lo)) * (bot - top) as f64).round() as i64;
        let grid = [225, 225, 225];
        for i in 1..5 {
            let x = l + (r - l) * i / 5;
            cv.line((x, top), (x, bot), grid);
        }
        for i in 1..4 {
            let y = top + (bot - top) * i / 4;
            cv.line((l, y), (r, y), grid);
        }
        if lo < 0.0 && hi > 0.0 {
            let y = ymap(0.0);
            for x in (l..r).step_by(6) {
                cv.line((x, y), ((x + 3).min(r), y), [120, 120, 120]);
            }
        }
        let black = [0, 0, 0];
        cv.line((l, top), (r, top), black);
        cv.line((l, bot), (r, bot), black);
        cv.line((l, top), (l, bot), black);
        cv.line((r, top), (r, bot), black);
        for (k, s) in self.series.iter().enumerate() {
            let c = PALETTE[k % PALETTE.len()];
            let mut prev: Option<(i64, i64)> = None;
            for (&t, &v) in self.t.iter().zip(s.iter()) {
                if !(t.is_finite() && v.is_finite()) {
                    prev = None;
                    continue;
                }
                let p = (xmap(t), ymap(v));
                if let Some(q) = prev {
                    if q != p {
                        cv.line(q, p, c);
                    }
                } else {
                    cv.set(p.0, p.1, c);
                }
                prev = Some(p);
            }
        }
        write_png(path, w, h, &cv.px)?;
        Ok((t0, t1, lo, hi))
    }
}

fn crc32(chunks: &[&[u8]]) -> u32 {
    let mut table = [0u32; 256];
    for (n, e) in table.iter_mut().enumerate() {
        let mut c = n as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
        *e = c;
    }
    let mut c = 0xFFFF_FFFFu32;
    for d in chunks {
        for &b in d.iter() {
            c = table[((c ^ b as u32) & 0xFF) as usize] ^ (c >> 8);
        }
    }
    c ^ 0xFFFF_FFFF
}

fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    out.extend_from_slice(kind);
    out.extend_from_slice(data);
    out.extend_from_slice(&crc32(&[kind, data]).to_be_bytes());
}

/// RGB8 image as PNG (scanlines with filter 0, zlib stream, RFC 1950/1951).
fn write_png(path: &Path, w: usize, h: usize, rgb: &[u8]) -> std::io::Result<()> {
    let mut raw = Vec::with_capacity(h * (3 * w + 1));
    for row in rgb.chunks(3 * w) {
        raw.push(0); // filter: none
        raw.extend_from_slice(row);
    }
    let mut encoder = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::best());
    encoder.write_all(&raw)?;
    let z = encoder.finish()?;
    let mut png = vec![0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A];
    let mut ihdr = Vec::with_capacity(13);
    ihdr.extend_from_slice(&(w as u32).to_be_bytes());
    ihdr.extend_from_slice(&(h as u32).to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    chunk(&mut png, b"IHDR", &ihdr);
    chunk(&mut png, b"IDAT", &z);
    chunk(&mut png, b"IEND", &[]);
    std::fs::File::create(path)?.write_all(&png)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc_and_png_structure() {
        // CRC-32 of "123456789" is 0xCBF43926 (the check value of the ISO-HDLC CRC).
        assert_eq!(crc32(&[b"123456789"]), 0xCBF4_3926);
        let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.01).collect();
        let s: Vec<f64> = t.iter().map(|t| (6.0 * t).sin()).collect();
        let p = std::env::temp_dir().join(format!("viaduct-png-{}.png", std::process::id()));
        let r = Plot {
            width: 200,
            height: 100,
            t: &t,
            series: vec![&s],
        }
        .write(&p)
        .unwrap();
        assert_eq!((r.0, r.1), (0.0, 0.99));
        assert!(r.2 < -0.99 && r.3 > 0.99);
        let bytes = std::fs::read(&p).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(&bytes[12..16], b"IHDR");
        // IDAT inflates to 100 rows of a filter byte (0) and 200 RGB pixels, and a mostly white
        // plot compresses well below its raw size.
        let n = u32::from_be_bytes(bytes[33..37].try_into().unwrap()) as usize;
        assert_eq!(&bytes[37..41], b"IDAT");
        let mut raw = Vec::new();
        std::io::Read::read_to_end(
            &mut flate2::read::ZlibDecoder::new(&bytes[41..41 + n]),
            &mut raw,
        )
        .unwrap();
        assert_eq!(raw.len(), 100 * 601);
        assert!(raw.chunks(601).all(|row| row[0] == 0));
        assert!(raw.contains(&255) && bytes.len() < 100 * 601 / 4);
        // CRC of the IDAT chunk as written.
        let crc = u32::from_be_bytes(bytes[41 + n..45 + n].try_into().unwrap());
        assert_eq!(crc, crc32(&[b"IDAT", &bytes[41..41 + n]]));
    }
}

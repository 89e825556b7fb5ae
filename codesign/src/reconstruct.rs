//! Rebuilding the stream from the samples that arrived: linear interpolation (the paper), zero-
//! order hold, or a cubic (Catmull–Rom) through the samples.
//!
//! The twin knows the arm up to its last received sample (the anchor). A new segment's samples
//! extend that knowledge: the slots from just after the anchor to the last new sample are filled
//! from the anchor and the new samples, so the tail of one segment (after its last sample) is
//! interpolated towards the next segment's first sample, as a continuous stream would be.

use crate::JOINTS;

/// How the stream is rebuilt.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Reconstruction {
    /// Straight lines between samples (the paper).
    #[default]
    Linear,
    /// Each sample held until the next.
    ZeroOrderHold,
    /// Catmull–Rom cubic through the samples.
    Cubic,
}

/// A known reading: its slot and joint angles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// Absolute slot.
    pub slot: u64,
    /// Joint angles, rad.
    pub q: [f64; JOINTS],
}

/// Fills the slots after `points[0]` (the anchor) up to and including the last point into `out`
/// (cleared first). `points` are sorted by slot with distinct slots. `before` is the value one
/// slot before the anchor, if known (the cubic's first tangent).
pub fn rebuild(kind: Reconstruction, points: &[Point], before: Option<&[f64; JOINTS]>, out: &mut Vec<[f64; JOINTS]>) {
    out.clear();
    if points.len() < 2 {
        return;
    }
    let (first, last) = (points[0].slot, points[points.len() - 1].slot);
    let mut i = 0;
    for slot in first + 1..=last {
        while points[i + 1].slot < slot {
            i += 1;
        }
        let (a, b) = (&points[i], &points[i + 1]);
        let t = (slot - a.slot) as f64 / (b.slot - a.slot) as f64;
        out.push(match kind {
            Reconstruction::Linear => lerp(&a.q, &b.q, t),
            Reconstruction::ZeroOrderHold => {
                if slot == b.slot {
                    b.q
                } else {
                    a.q
                }
            }
            Reconstruction::Cubic => {
                // tangents from the neighbours, scaled to the uneven spacing
                let p0 = match (i, before) {
                    (0, Some(bq)) => core::array::from_fn(|j| a.q[j] + (bq[j] - a.q[j]) * (b.slot - a.slot) as f64),
                    (0, None) => mirror(&b.q, &a.q),
                    _ => rescale(&points[i - 1], a, b),
                };
                let p3 = if i + 2 < points.len() { rescale(&points[i + 2], b, a) } else { mirror(&a.q, &b.q) };
                catmull_rom(&p0, &a.q, &b.q, &p3, t)
            }
        });
    }
}

fn lerp(a: &[f64; JOINTS], b: &[f64; JOINTS], t: f64) -> [f64; JOINTS] {
    core::array::from_fn(|j| a[j] + (b[j] - a[j]) * t)
}

/// `from` mirrored about `to`: the next point of the line through both, one spacing on.
fn mirror(from: &[f64; JOINTS], to: &[f64; JOINTS]) -> [f64; JOINTS] {
    core::array::from_fn(|j| 2.0 * to[j] - from[j])
}

/// Neighbour `n` of the interval (`near`, `far`), moved along its line to the interval's spacing.
fn rescale(n: &Point, near: &Point, far: &Point) -> [f64; JOINTS] {
    let span = far.slot.abs_diff(near.slot) as f64;
    let gap = n.slot.abs_diff(near.slot) as f64;
    core::array::from_fn(|j| near.q[j] + (n.q[j] - near.q[j]) * span / gap)
}

fn catmull_rom(
    p0: &[f64; JOINTS],
    p1: &[f64; JOINTS],
    p2: &[f64; JOINTS],
    p3: &[f64; JOINTS],
    t: f64,
) -> [f64; JOINTS] {
    let (t2, t3) = (t * t, t * t * t);
    core::array::from_fn(|j| {
        0.5 * (2.0 * p1[j]
            + (-p0[j] + p2[j]) * t
            + (2.0 * p0[j] - 5.0 * p1[j] + 4.0 * p2[j] - p3[j]) * t2
            + (-p0[j] + 3.0 * p1[j] - 3.0 * p2[j] + p3[j]) * t3)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(slot: u64, v: f64) -> Point {
        Point { slot, q: [v; JOINTS] }
    }

    fn col(out: &[[f64; JOINTS]]) -> Vec<f64> {
        out.iter().map(|q| q[0]).collect()
    }

    #[test]
    fn linear_by_hand() {
        let mut out = Vec::new();
        rebuild(Reconstruction::Linear, &[p(10, 0.0), p(14, 4.0), p(18, 0.0)], None, &mut out);
        assert_eq!(col(&out), vec![1.0, 2.0, 3.0, 4.0, 3.0, 2.0, 1.0, 0.0]);
    }

    #[test]
    fn zero_order_hold_by_hand() {
        let mut out = Vec::new();
        rebuild(Reconstruction::ZeroOrderHold, &[p(0, 1.0), p(3, 5.0), p(5, 2.0)], None, &mut out);
        assert_eq!(col(&out), vec![1.0, 1.0, 5.0, 5.0, 2.0]);
    }

    #[test]
    fn cubic_passes_through_the_samples_and_is_exact_on_a_line() {
        let mut out = Vec::new();
        let points = [p(0, 0.0), p(3, 0.3), p(10, 1.0), p(15, 1.5), p(20, 2.0)];
        rebuild(Reconstruction::Cubic, &points, Some(&[-0.1; JOINTS]), &mut out);
        for (i, v) in col(&out).iter().enumerate() {
            let slot = i + 1;
            assert!((v - slot as f64 * 0.1).abs() < 1e-12, "slot {slot}: {v}");
        }
    }

    #[test]
    fn fewer_than_two_points_fill_nothing() {
        let mut out = vec![[1.0; JOINTS]];
        rebuild(Reconstruction::Linear, &[p(3, 1.0)], None, &mut out);
        assert!(out.is_empty());
    }
}

//! A k-d tree over the points of a delay embedding (or any flat `n × dim` point set), written
//! for the queries the chaos metrics need: nearest neighbour with an acceptance filter (Theiler
//! window, "distance > 0"), k nearest neighbours, and "visit every point closer than r".
//!
//! Why a k-d tree although MODELS.md warns that m = 6 defeats it: the cost of a k-d tree query
//! grows with the *intrinsic* dimension of the data, not with the embedding dimension. A
//! low-dimensional attractor (D2 ≈ 1–3) embedded in m = 6–10 keeps queries near-logarithmic.
//! Measured (2 cores, Rosenstein LLE = one nearest-neighbour query per point, 100k points):
//! Lorenz x at m = 6: 0.16 s, time ∝ N^0.7–1.1 from 10k to 100k (`scripts/bench_chaos.py`);
//! white noise, the worst case because it fills the embedding space: m = 3 0.08 s, m = 6
//! 0.6 s, m = 10 15 s. So m = 6 does not defeat it on attractors or even on noise; only noise
//! at m ≈ 10 drifts towards brute force — where box-assisted grids, which prune on a 2–3-D
//! projection, degrade too. Memory is O(n·dim): one reordered copy of the coordinates.
//!
//! Distances are "reduced": squared for the Euclidean norm, plain for the maximum norm, so
//! comparisons never need a square root.

/// The norm used for distances between embedded vectors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Norm {
    /// Euclidean (L2) norm — Rosenstein, Grassberger–Procaccia, nolds.
    Euclidean,
    /// Maximum (L∞) norm — Cao's method.
    Max,
}

impl Norm {
    /// Reduced distance between two points, stopping early once it exceeds `bound`.
    #[inline]
    pub fn reduced(self, a: &[f64], b: &[f64], bound: f64) -> f64 {
        match self {
            Norm::Euclidean => {
                let mut acc = 0.0;
                for (x, y) in a.iter().zip(b) {
                    let d = x - y;
                    acc += d * d;
                    if acc > bound {
                        return acc;
                    }
                }
                acc
            }
            Norm::Max => {
                let mut acc: f64 = 0.0;
                for (x, y) in a.iter().zip(b) {
                    acc = acc.max((x - y).abs());
                    if acc > bound {
                        return acc;
                    }
                }
                acc
            }
        }
    }
    /// Reduced form of a true distance `r`.
    #[inline]
    pub fn reduce(self, r: f64) -> f64 {
        match self {
            Norm::Euclidean => r * r,
            Norm::Max => r,
        }
    }
    /// True distance from a reduced one.
    #[inline]
    pub fn unreduce(self, d: f64) -> f64 {
        match self {
            Norm::Euclidean => d.sqrt(),
            Norm::Max => d,
        }
    }
    #[inline]
    fn axis(self, diff: f64) -> f64 {
        match self {
            Norm::Euclidean => diff * diff,
            Norm::Max => diff.abs(),
        }
    }
}

const LEAF: usize = 12;

#[derive(Clone, Copy, Debug)]
enum Node {
    /// Points `start..end` of the reordered arrays.
    Leaf { start: u32, end: u32 },
    /// Split on `dim` at `value`; `left` holds coordinates ≤ value.
    Split {
        dim: u32,
        value: f64,
        left: u32,
        right: u32,
    },
}

/// A static k-d tree. Points are identified by the index they had in the input.
pub struct KdTree {
    dim: usize,
    norm: Norm,
    /// Coordinates in tree order, `dim` per point.
    coords: Vec<f64>,
    /// Original index of each point in tree order.
    ids: Vec<u32>,
    nodes: Vec<Node>,
}

impl KdTree {
    /// Builds the tree over points `0..n` of the flat array `points` (`n × dim`).
    pub fn new(points: &[f64], dim: usize, norm: Norm) -> Self {
        assert!(dim > 0 && points.len().is_multiple_of(dim));
        let n = points.len() / dim;
        assert!(n < u32::MAX as usize);
        let mut ids: Vec<u32> = (0..n as u32).collect();
        let mut nodes = Vec::with_capacity(2 * n / LEAF + 2);
        if n > 0 {
            build(points, dim, &mut ids, 0, &mut nodes);
        }
        let mut coords = Vec::with_capacity(points.len());
        for &i in &ids {
            let i = i as usize;
            coords.extend_from_slice(&points[i * dim..(i + 1) * dim]);
        }
        KdTree {
            dim,
            norm,
            coords,
            ids,
            nodes,
        }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    /// True when the tree holds no points.
    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }

    /// The norm the tree measures with.
    pub fn norm(&self) -> Norm {
        self.norm
    }

    /// Nearest accepted point to `q`: `(index, true distance)`. `accept(index, reduced
    /// distance)` filters candidates (Theiler window, zero distances, …).
    pub fn nearest<F: Fn(usize, f64) -> bool>(&self, q: &[f64], accept: F) -> Option<(usize, f64)> {
        let mut best = (usize::MAX, f64::INFINITY);
        if !self.nodes.is_empty() {
            self.nearest_rec(0, q, &accept, &mut best);
        }
        (best.0 != usize::MAX).then(|| (best.0, self.norm.unreduce(best.1)))
    }

    fn nearest_rec<F: Fn(usize, f64) -> bool>(
        &self,
        node: usize,
        q: &[f64],
        accept: &F,
        best: &mut (usize, f64),
    ) {
        match self.nodes[node] {
            Node::Leaf { start, end } => {
                for p in start as usize..end as usize {
                    let c = &self.coords[p * self.dim..(p + 1) * self.dim];
                    let d = self.norm.reduced(q, c, best.1);
                    if d < best.1 {
                        let id = self.ids[p] as usize;
                        if accept(id, d) {
                            *best = (id, d);
                        }
                    }
                }
            }
            Node::Split {
                dim,
                value,
                left,
                right,
            } => {
                let diff = q[dim as usize] - value;
                let (near, far) = if diff <= 0.0 {
                    (left, right)
                } else {
                    (right, left)
                };
                self.nearest_rec(near as usize, q, accept, best);
                if self.norm.axis(diff) < best.1 {
                    self.nearest_rec(far as usize, q, accept, best);
                }
            }
        }
    }

    /// The `k` nearest accepted points, closest first, as `(index, true distance)`.
    pub fn k_nearest<F: Fn(usize, f64) -> bool>(
        &self,
        q: &[f64],
        k: usize,
        accept: F,
    ) -> Vec<(usize, f64)> {
        let mut heap: Vec<(usize, f64)> = Vec::with_capacity(k + 1);
        if k > 0 && !self.nodes.is_empty() {
            self.knn_rec(0, q, k, &accept, &mut heap);
        }
        heap.into_iter()
            .map(|(i, d)| (i, self.norm.unreduce(d)))
            .collect()
    }

    fn knn_rec<F: Fn(usize, f64) -> bool>(
        &self,
        node: usize,
        q: &[f64],
        k: usize,
        accept: &F,
        best: &mut Vec<(usize, f64)>,
    ) {
        let bound = |best: &Vec<(usize, f64)>| {
            if best.len() < k {
                f64::INFINITY
            } else {
                best[k - 1].1
            }
        };
        match self.nodes[node] {
            Node::Leaf { start, end } => {
                for p in start as usize..end as usize {
                    let b = bound(best);
                    let c = &self.coords[p * self.dim..(p + 1) * self.dim];
                    let d = self.norm.reduced(q, c, b);
                    if d < b {
                        let id = self.ids[p] as usize;
                        if accept(id, d) {
                            // Sorted insertion into a list of at most k entries.
                            let pos = best.partition_point(|e| e.1 <= d);
                            best.insert(pos, (id, d));
                            best.truncate(k);
                        }
                    }
                }
            }
            Node::Split {
                dim,
                value,
                left,
                right,
            } => {
                let diff = q[dim as usize] - value;
                let (near, far) = if diff <= 0.0 {
                    (left, right)
                } else {
                    (right, left)
                };
                self.knn_rec(near as usize, q, k, accept, best);
                if self.norm.axis(diff) < bound(best) {
                    self.knn_rec(far as usize, q, k, accept, best);
                }
            }
        }
    }

    /// Calls `visit(index, reduced distance)` for every point with reduced distance `< r_red`
    /// (strictly less, as in nolds' `dists < r`).
    pub fn within<F: FnMut(usize, f64)>(&self, q: &[f64], r_red: f64, mut visit: F) {
        if !self.nodes.is_empty() {
            self.within_rec(0, q, r_red, &mut visit);
        }
    }

    fn within_rec<F: FnMut(usize, f64)>(&self, node: usize, q: &[f64], r_red: f64, visit: &mut F) {
        match self.nodes[node] {
            Node::Leaf { start, end } => {
                for p in start as usize..end as usize {
                    let c = &self.coords[p * self.dim..(p + 1) * self.dim];
                    let d = self.norm.reduced(q, c, r_red);
                    if d < r_red {
                        visit(self.ids[p] as usize, d);
                    }
                }
            }
            Node::Split {
                dim,
                value,
                left,
                right,
            } => {
                let diff = q[dim as usize] - value;
                let ax = self.norm.axis(diff);
                if diff <= 0.0 {
                    self.within_rec(left as usize, q, r_red, visit);
                    if ax < r_red {
                        self.within_rec(right as usize, q, r_red, visit);
                    }
                } else {
                    self.within_rec(right as usize, q, r_red, visit);
                    if ax < r_red {
                        self.within_rec(left as usize, q, r_red, visit);
                    }
                }
            }
        }
    }
}

/// Recursive median split on the dimension of largest spread; returns the node id.
fn build(points: &[f64], dim: usize, ids: &mut [u32], offset: usize, nodes: &mut Vec<Node>) -> u32 {
    let me = nodes.len();
    let n = ids.len();
    if n <= LEAF {
        nodes.push(Node::Leaf {
            start: offset as u32,
            end: (offset + n) as u32,
        });
        return me as u32;
    }
    let coord = |i: u32, d: usize| points[i as usize * dim + d];
    let mut best_dim = 0;
    let mut best_spread = -1.0;
    for d in 0..dim {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &i in ids.iter() {
            let c = coord(i, d);
            lo = lo.min(c);
            hi = hi.max(c);
        }
        if hi - lo > best_spread {
            best_spread = hi - lo;
            best_dim = d;
        }
    }
    if best_spread <= 0.0 {
        // All points identical: no split can separate them.
        nodes.push(Node::Leaf {
            start: offset as u32,
            end: (offset + n) as u32,
        });
        return me as u32;
    }
    let mid = n / 2;
    ids.select_nth_unstable_by(mid, |&a, &b| {
        coord(a, best_dim).total_cmp(&coord(b, best_dim))
    });
    let value = coord(ids[mid], best_dim);
    // Left: ids[..mid] (≤ value), right: ids[mid..] (≥ value).
    nodes.push(Node::Leaf { start: 0, end: 0 }); // placeholder
    let (l, r) = ids.split_at_mut(mid);
    let left = build(points, dim, l, offset, nodes);
    let right = build(points, dim, r, offset + mid, nodes);
    nodes[me] = Node::Split {
        dim: best_dim as u32,
        value,
        left,
        right,
    };
    me as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn matches_brute_force() {
        let mut s = 7;
        for norm in [Norm::Euclidean, Norm::Max] {
            let dim = 4;
            let pts: Vec<f64> = (0..2000 * dim).map(|_| lcg(&mut s)).collect();
            let tree = KdTree::new(&pts, dim, norm);
            for qi in (0..2000usize).step_by(37) {
                let q = &pts[qi * dim..(qi + 1) * dim];
                let accept = |j: usize, _d: f64| j.abs_diff(qi) > 3;
                let (j, d) = tree.nearest(q, accept).unwrap();
                let mut bf: Vec<(usize, f64)> = (0..2000usize)
                    .filter(|&j| j.abs_diff(qi) > 3)
                    .map(|j| {
                        let dd = norm.reduced(q, &pts[j * dim..(j + 1) * dim], f64::INFINITY);
                        (j, norm.unreduce(dd))
                    })
                    .collect();
                bf.sort_by(|a, b| a.1.total_cmp(&b.1));
                assert_eq!(j, bf[0].0);
                assert!((d - bf[0].1).abs() < 1e-12);
                let knn = tree.k_nearest(q, 5, accept);
                for (a, b) in knn.iter().zip(&bf) {
                    assert!((a.1 - b.1).abs() < 1e-12);
                }
                let r = 0.3;
                let mut count = 0;
                tree.within(q, norm.reduce(r), |_, _| count += 1);
                let want = (0..2000usize)
                    .filter(|&j| {
                        norm.unreduce(norm.reduced(q, &pts[j * dim..(j + 1) * dim], f64::INFINITY))
                            < r
                    })
                    .count();
                assert_eq!(count, want);
            }
        }
    }
}

//! The region graph the STGCN convolves over, and its Chebyshev basis.
//!
//! Weights follow Yu et al. (2018): w_ij = exp(−d_ij² / σ²) over region-centroid distances,
//! kept only between regions a road connects (some arc of the routable graph leaves one region
//! and enters the other), σ = the mean distance of connected pairs. The scaled Laplacian
//! L̃ = 2L/λ_max − I of L = I − D^{-1/2} W D^{-1/2} gives the basis T_0 = I, T_1 = L̃,
//! T_k = 2 L̃ T_{k−1} − T_{k−2}.
use star_roadnet::{EdgeIdx, Regions, RoadNetwork};

/// A dense K × K matrix, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrix {
    pub n: usize,
    pub values: Vec<f64>,
}

impl Matrix {
    pub fn zeros(n: usize) -> Self {
        Self {
            n,
            values: vec![0.0; n * n],
        }
    }

    pub fn identity(n: usize) -> Self {
        let mut m = Self::zeros(n);
        for i in 0..n {
            m.values[i * n + i] = 1.0;
        }
        m
    }

    /// Unit weights of a ring 0 — 1 — … — n−1 — 0 (synthetic data, tests, benches).
    pub fn ring(n: usize) -> Self {
        let mut w = Self::zeros(n);
        for i in 0..n {
            let j = (i + 1) % n;
            w.set(i, j, 1.0);
            w.set(j, i, 1.0);
        }
        w
    }

    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.values[i * self.n + j]
    }

    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        self.values[i * self.n + j] = v;
    }

    fn mul(&self, other: &Self) -> Self {
        let n = self.n;
        let mut out = Self::zeros(n);
        for i in 0..n {
            for k in 0..n {
                let a = self.get(i, k);
                if a != 0.0 {
                    for j in 0..n {
                        out.values[i * n + j] += a * other.get(k, j);
                    }
                }
            }
        }
        out
    }

    fn lin(&self, a: f64, other: &Self, b: f64) -> Self {
        Self {
            n: self.n,
            values: self
                .values
                .iter()
                .zip(&other.values)
                .map(|(x, y)| a * x + b * y)
                .collect(),
        }
    }
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum GraphError {
    #[error("the region graph needs at least 2 regions, got {0}")]
    TooSmall(usize),
    #[error("weights must be a symmetric, non-negative {0}×{0} matrix")]
    BadWeights(usize),
    #[error("the Chebyshev order Ks must be at least 1")]
    BadOrder,
}

/// Region adjacency weights from a road network and its regions.
pub fn region_weights(net: &RoadNetwork, regions: &Regions) -> Result<Matrix, GraphError> {
    let k = regions.count();
    if k < 2 {
        return Err(GraphError::TooSmall(k));
    }
    let mut connected = vec![false; k * k];
    for from in 0..net.edges().len() as u32 {
        let Some(a) = regions.of_edge(EdgeIdx(from)) else {
            continue;
        };
        for arc in net.arcs(EdgeIdx(from)) {
            if let Some(b) = regions.of_edge(arc.to)
                && a != b
            {
                connected[a.0 as usize * k + b.0 as usize] = true;
                connected[b.0 as usize * k + a.0 as usize] = true;
            }
        }
    }
    let centroid: Vec<_> = regions.iter().map(|r| regions.centroid(r)).collect();
    let distance =
        |i: usize, j: usize| (centroid[i].x - centroid[j].x).hypot(centroid[i].y - centroid[j].y);
    let pairs: Vec<f64> = (0..k)
        .flat_map(|i| (0..k).map(move |j| (i, j)))
        .filter(|(i, j)| i < j && connected[i * k + j])
        .map(|(i, j)| distance(i, j))
        .collect();
    let sigma = if pairs.is_empty() {
        1.0
    } else {
        pairs.iter().sum::<f64>() / pairs.len() as f64
    };
    let mut w = Matrix::zeros(k);
    for i in 0..k {
        for j in 0..k {
            if i != j && connected[i * k + j] {
                let d = distance(i, j) / sigma;
                w.set(i, j, (-d * d).exp());
            }
        }
    }
    Ok(w)
}

/// The largest eigenvalue of a symmetric matrix, by power iteration (the Laplacian's is in [0, 2]).
fn largest_eigenvalue(m: &Matrix) -> f64 {
    let n = m.n;
    let mut v: Vec<f64> = (0..n).map(|i| 1.0 + i as f64 / n as f64).collect();
    let mut lambda = 0.0;
    for _ in 0..500 {
        let w: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| m.get(i, j) * v[j]).sum())
            .collect();
        let norm = w.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm < 1e-12 {
            return 0.0;
        }
        let next: Vec<f64> = w.iter().map(|x| x / norm).collect();
        let rayleigh: f64 = (0..n)
            .map(|i| next[i] * (0..n).map(|j| m.get(i, j) * next[j]).sum::<f64>())
            .sum();
        if (rayleigh - lambda).abs() < 1e-12 {
            return rayleigh;
        }
        lambda = rayleigh;
        v = next;
    }
    lambda
}

/// L̃ = 2L/λ_max − I for the normalised Laplacian of `w`; an isolated region keeps L_ii = 1.
pub fn scaled_laplacian(w: &Matrix) -> Result<Matrix, GraphError> {
    let n = w.n;
    if n < 2 {
        return Err(GraphError::TooSmall(n));
    }
    for i in 0..n {
        for j in 0..n {
            // NaN is refused too: it is neither negative nor non-negative.
            let weight = w.get(i, j);
            if weight.is_nan() || weight < 0.0 || (weight - w.get(j, i)).abs() > 1e-12 {
                return Err(GraphError::BadWeights(n));
            }
        }
    }
    let degree: Vec<f64> = (0..n).map(|i| (0..n).map(|j| w.get(i, j)).sum()).collect();
    let mut l = Matrix::identity(n);
    for i in 0..n {
        for j in 0..n {
            if degree[i] > 0.0 && degree[j] > 0.0 {
                l.set(
                    i,
                    j,
                    l.get(i, j) - w.get(i, j) / (degree[i] * degree[j]).sqrt(),
                );
            }
        }
    }
    let lambda_max = largest_eigenvalue(&l).max(1e-6);
    Ok(l.lin(2.0 / lambda_max, &Matrix::identity(n), -1.0))
}

/// T_0 … T_{ks−1} of the scaled Laplacian.
pub fn chebyshev_basis(scaled: &Matrix, ks: usize) -> Result<Vec<Matrix>, GraphError> {
    if ks == 0 {
        return Err(GraphError::BadOrder);
    }
    let mut basis = vec![Matrix::identity(scaled.n)];
    if ks > 1 {
        basis.push(scaled.clone());
    }
    while basis.len() < ks {
        let k = basis.len();
        let next = scaled.mul(&basis[k - 1]).lin(2.0, &basis[k - 2], -1.0);
        basis.push(next);
    }
    Ok(basis)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The path graph 0 — 1 — 2 with unit weights.
    fn path() -> Matrix {
        let mut w = Matrix::zeros(3);
        for (i, j) in [(0, 1), (1, 2)] {
            w.set(i, j, 1.0);
            w.set(j, i, 1.0);
        }
        w
    }

    #[test]
    fn chebyshev_basis_of_a_path_graph_matches_the_hand_computation() {
        // Degrees 1, 2, 1: L = I − D^{-1/2} W D^{-1/2} has off-diagonals −1/√2 between
        // neighbours; its eigenvalues are 0, 1, 2, so λ_max = 2 and L̃ = L − I.
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let scaled = scaled_laplacian(&path()).unwrap();
        let expected_t1 = [0.0, -s, 0.0, -s, 0.0, -s, 0.0, -s, 0.0];
        for (a, b) in scaled.values.iter().zip(expected_t1) {
            assert!((a - b).abs() < 1e-9, "{:?}", scaled.values);
        }
        let basis = chebyshev_basis(&scaled, 3).unwrap();
        assert_eq!(basis[0], Matrix::identity(3));
        // T_2 = 2 L̃² − I: L̃² = [[½,0,½],[0,1,0],[½,0,½]].
        let expected_t2 = [0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0];
        for (a, b) in basis[2].values.iter().zip(expected_t2) {
            assert!((a - b).abs() < 1e-9, "{:?}", basis[2].values);
        }
    }

    #[test]
    fn bad_graphs_are_errors() {
        assert_eq!(
            scaled_laplacian(&Matrix::zeros(1)),
            Err(GraphError::TooSmall(1))
        );
        let mut w = path();
        w.set(0, 2, 0.5);
        assert_eq!(scaled_laplacian(&w), Err(GraphError::BadWeights(3)));
        assert_eq!(
            chebyshev_basis(&Matrix::identity(3), 0),
            Err(GraphError::BadOrder)
        );
    }
}

//! What the networks read. An agent's input is its observation o_v (as the bridge or the
//! policy service builds it: normalised location, τ_v / N, on-board count, and the k nearest
//! open requests' age / W, pickup and drop-off) followed by the forecast ĥ_t relative to its
//! mean, so the scale of traffic in a network does not change what the network sees. The
//! global state s_t is ĥ_t (relative) and the mean of the agents' observations.

/// ĥ_r / (mean ĥ + 1): 1 is average congestion, the +1 keeps an empty network finite.
pub fn relative_forecast(forecast: &[f64]) -> Vec<f32> {
    let mean = if forecast.is_empty() {
        0.0
    } else {
        forecast.iter().sum::<f64>() / forecast.len() as f64
    };
    forecast.iter().map(|h| (h / (mean + 1.0)) as f32).collect()
}

/// o_v ++ relative ĥ_t.
pub fn agent_input(observation: &[f32], relative_forecast: &[f32]) -> Vec<f32> {
    let mut input = Vec::with_capacity(observation.len() + relative_forecast.len());
    input.extend_from_slice(observation);
    input.extend_from_slice(relative_forecast);
    input
}

/// relative ĥ_t ++ mean over agents of o_v (zeros without agents).
pub fn global_state(
    relative_forecast: &[f32],
    observations: &[&[f32]],
    observation_dim: usize,
) -> Vec<f32> {
    let mut state = relative_forecast.to_vec();
    let mut mean = vec![0.0f32; observation_dim];
    for o in observations {
        for (m, v) in mean.iter_mut().zip(o.iter()) {
            *m += v / observations.len() as f32;
        }
    }
    state.extend(mean);
    state
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_and_state_have_the_stated_layout() {
        let h = relative_forecast(&[1.0, 3.0]);
        assert_eq!(h, [1.0 / 3.0, 1.0]);
        assert_eq!(agent_input(&[0.5, 0.25], &h), [0.5, 0.25, 1.0 / 3.0, 1.0]);
        let (a, b) = ([1.0f32, 0.0], [0.0f32, 1.0]);
        assert_eq!(global_state(&h, &[&a, &b], 2), [1.0 / 3.0, 1.0, 0.5, 0.5]);
        assert_eq!(global_state(&h, &[], 2), [1.0 / 3.0, 1.0, 0.0, 0.0]);
    }
}

//! Expected CO2 of driving, from SUMO's HBEFA3 emission model.
//!
//! SUMO's HBEFA3 helper computes a pollutant's rate as
//! `max((c0 + c1·a·v + c2·a²·v + c3·v + c4·v² + c5·v³) / 3.6, 0)` mg/s with v in m/s and a in
//! m/s², and the coefficients of each class from the HBEFA 3.1 tables (SUMO's
//! `HelpersHBEFA3.cpp`). We use the CO2 row; a route's expected CO2 assumes each edge is driven
//! at the constant speed length / travel time (the c_nm of the paper's Eq. 1).

/// An HBEFA3 emission class we model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Hbefa3Class {
    /// Passenger car, gasoline, Euro 4: the fleet's class (`HBEFA3/PC_G_EU4`).
    PcGEu4,
}

impl Hbefa3Class {
    /// CO2(total) coefficients c0..c5 of SUMO's HBEFA3 table.
    const fn co2_coefficients(self) -> [f64; 6] {
        match self {
            Self::PcGEu4 => [9449.0, 938.4, 0.0, -467.1, 28.26, 0.0],
        }
    }

    pub fn sumo_name(self) -> &'static str {
        match self {
            Self::PcGEu4 => "HBEFA3/PC_G_EU4",
        }
    }
}

/// The CO2 rate and per-edge expectations of one class.
#[derive(Debug, Clone, Copy)]
pub struct Hbefa3Co2 {
    c: [f64; 6],
}

impl Hbefa3Co2 {
    pub const fn new(class: Hbefa3Class) -> Self {
        Self {
            c: class.co2_coefficients(),
        }
    }

    /// CO2 emission rate in mg/s at speed `v` (m/s) and acceleration `a` (m/s²).
    pub fn rate_mg_per_s(&self, v: f64, a: f64) -> f64 {
        let c = &self.c;
        ((c[0] + c[1] * a * v + c[2] * a * a * v + c[3] * v + c[4] * v * v + c[5] * v * v * v)
            / 3.6)
            .max(0.0)
    }

    /// Grams of CO2 to cover `length_m` in `time_s` at constant speed.
    pub fn grams_for(&self, length_m: f64, time_s: f64) -> f64 {
        if time_s <= 0.0 {
            return 0.0;
        }
        self.rate_mg_per_s(length_m / time_s, 0.0) * time_s / 1000.0
    }
}

impl Default for Hbefa3Co2 {
    fn default() -> Self {
        Self::new(Hbefa3Class::PcGEu4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rate_matches_the_hbefa3_polynomial() {
        let m = Hbefa3Co2::default();
        // Standing: c0 / 3.6.
        assert!((m.rate_mg_per_s(0.0, 0.0) - 9449.0 / 3.6).abs() < 1e-9);
        // 50 km/h cruise, by hand: (9449 - 467.1·13.8889 + 28.26·13.8889²) / 3.6.
        let v = 50.0 / 3.6;
        let expected = (9449.0 - 467.1 * v + 28.26 * v * v) / 3.6;
        assert!((m.rate_mg_per_s(v, 0.0) - expected).abs() < 1e-9);
        // Accelerating costs more than cruising.
        assert!(m.rate_mg_per_s(v, 1.0) > m.rate_mg_per_s(v, 0.0));
    }

    #[test]
    fn grams_per_km_is_plausible_for_a_petrol_car() {
        let m = Hbefa3Co2::default();
        let g_per_km = m.grams_for(1000.0, 1000.0 / (50.0 / 3.6));
        assert!((120.0..250.0).contains(&g_per_km), "{g_per_km} g/km");
        // Congestion (10 km/h) emits more per km than free flow.
        assert!(m.grams_for(1000.0, 360.0) > g_per_km);
    }
}

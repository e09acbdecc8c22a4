//! `--idle parking`: the fleet's legal places and which vehicle holds a space at which. An
//! idle vehicle that stands anywhere but at the place it holds is sent to the nearest place
//! with a free space (by free-flow time, within [`SEARCH_RADIUS_S`]); with none free in
//! reach it cruises one leg and looks again where it stops. A vehicle holds its space from
//! when it is sent there until it is dispatched or rebalanced elsewhere, so two vehicles
//! never head for the last space of a place and no place ever holds more than its spaces.
use crate::metrics::ParkingUse;
use star_roadnet::{EdgeIdx, EdgeWeights, RoadNetwork, nearest_by_time};
use star_scenarios::parking::ParkingPlaces;
use std::collections::HashMap;

/// How far an idle vehicle looks for a free space: 5 minutes' free-flow drive (about 2 km
/// on Lower Manhattan's streets), past which it cruises instead of crossing the city.
pub(super) const SEARCH_RADIUS_S: f32 = 300.0;

pub(super) struct Parking {
    edges: Vec<EdgeIdx>,
    spaces: Vec<u32>,
    held: Vec<u32>,
    place_of_edge: HashMap<EdgeIdx, usize>,
    /// The place each fleet vehicle holds a space at.
    holder: Vec<Option<usize>>,
    weights: EdgeWeights,
    peak_spaces_held: u64,
    peak_place_fill: f64,
    searches_without_space: u64,
}

impl Parking {
    /// `places` must be on `net` ([`ParkingPlaces::check_on`]).
    pub(super) fn new(net: &RoadNetwork, places: &ParkingPlaces, fleet: usize) -> Self {
        let mut edges = Vec::new();
        let mut spaces = Vec::new();
        let mut place_of_edge = HashMap::new();
        for p in &places.places {
            if let Ok(idx) = net.edge_idx(&p.edge) {
                place_of_edge.insert(idx, edges.len());
                edges.push(idx);
                spaces.push(p.spaces);
            }
        }
        Self {
            held: vec![0; edges.len()],
            edges,
            spaces,
            place_of_edge,
            holder: vec![None; fleet],
            weights: net.free_flow(),
            peak_spaces_held: 0,
            peak_place_fill: 0.0,
            searches_without_space: 0,
        }
    }

    /// The edge of the place vehicle `v` holds a space at.
    pub(super) fn held_edge(&self, v: usize) -> Option<EdgeIdx> {
        self.holder[v].map(|p| self.edges[p])
    }

    /// Vehicle `v` gives up its space (dispatched, or sent elsewhere).
    pub(super) fn release(&mut self, v: usize) {
        if let Some(p) = self.holder[v].take() {
            self.held[p] -= 1;
        }
    }

    /// Releases `v`'s space and holds one at the place with a free space nearest `from`
    /// (the edge `v` stands on, or the target it is sent to): that place's edge, or `None`
    /// when no place within the radius has one.
    pub(super) fn hold_nearest(
        &mut self,
        net: &RoadNetwork,
        v: usize,
        from: EdgeIdx,
    ) -> Option<EdgeIdx> {
        self.release(v);
        let (held, spaces, place_of_edge) = (&self.held, &self.spaces, &self.place_of_edge);
        let found = nearest_by_time(net, &self.weights, from, SEARCH_RADIUS_S, |e| {
            place_of_edge.get(&e).is_some_and(|&p| held[p] < spaces[p])
        });
        let Some((edge, _)) = found else {
            self.searches_without_space += 1;
            return None;
        };
        let p = self.place_of_edge[&edge];
        self.held[p] += 1;
        self.holder[v] = Some(p);
        let total: u64 = self.held.iter().map(|&h| u64::from(h)).sum();
        self.peak_spaces_held = self.peak_spaces_held.max(total);
        self.peak_place_fill = self
            .peak_place_fill
            .max(f64::from(self.held[p]) / f64::from(self.spaces[p]));
        Some(edge)
    }

    pub(super) fn usage(&self) -> ParkingUse {
        ParkingUse {
            places: self.edges.len(),
            spaces: self.spaces.iter().map(|&s| u64::from(s)).sum(),
            peak_spaces_held: self.peak_spaces_held,
            peak_place_fill: self.peak_place_fill,
            searches_without_space: self.searches_without_space,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use star_scenarios::parking::ParkingPlace;

    /// A line of five 100 m streets both ways, 10 m/s (10 s each), joined end to end.
    fn line() -> RoadNetwork {
        let mut xml = String::from(
            "<net version=\"1.20\"><location netOffset=\"0,0\" convBoundary=\"0,0,500,0\" origBoundary=\"0,0,500,0\" projParameter=\"!\"/>\n",
        );
        for i in 0..5 {
            for (id, from, to) in [(format!("F{i}"), i, i + 1), (format!("B{i}"), i + 1, i)] {
                xml += &format!(
                    "<edge id=\"{id}\" from=\"J{from}\" to=\"J{to}\"><lane id=\"{id}_0\" index=\"0\" speed=\"10\" length=\"100\" shape=\"0,0 100,0\"/></edge>\n"
                );
            }
        }
        for j in 0..6 {
            xml += &format!(
                "<junction id=\"J{j}\" type=\"priority\" x=\"{}\" y=\"0\"/>\n",
                j * 100
            );
        }
        for i in 0..5 {
            // Straight on both ways, and a U-turn at each end and in between.
            if i + 1 < 5 {
                xml += &format!(
                    "<connection from=\"F{i}\" to=\"F{}\" fromLane=\"0\" toLane=\"0\" dir=\"s\" state=\"M\"/>\n",
                    i + 1
                );
                xml += &format!(
                    "<connection from=\"B{}\" to=\"B{i}\" fromLane=\"0\" toLane=\"0\" dir=\"s\" state=\"M\"/>\n",
                    i + 1
                );
            }
            xml += &format!(
                "<connection from=\"F{i}\" to=\"B{i}\" fromLane=\"0\" toLane=\"0\" dir=\"t\" state=\"M\"/>\n"
            );
            xml += &format!(
                "<connection from=\"B{i}\" to=\"F{i}\" fromLane=\"0\" toLane=\"0\" dir=\"t\" state=\"M\"/>\n"
            );
        }
        xml += "</net>\n";
        RoadNetwork::from_xml("line", &xml, star_roadnet::VehicleClass::TAXI).unwrap()
    }

    fn places(list: &[(&str, u32)]) -> ParkingPlaces {
        ParkingPlaces {
            places: list
                .iter()
                .map(|(e, s)| ParkingPlace {
                    edge: e.to_string(),
                    spaces: *s,
                })
                .collect(),
        }
    }

    #[test]
    fn a_full_place_sends_the_next_vehicle_on_and_no_place_is_ever_overfull() {
        let net = line();
        let e = |id: &str| net.edge_idx(id).unwrap();
        // Two spaces on F1 (next to F0), one on F3, none in between.
        let mut parking = Parking::new(&net, &places(&[("F1", 2), ("F3", 1)]), 5);
        assert_eq!(parking.hold_nearest(&net, 0, e("F0")), Some(e("F1")));
        assert_eq!(parking.hold_nearest(&net, 1, e("F0")), Some(e("F1")));
        assert_eq!(
            parking.hold_nearest(&net, 2, e("F0")),
            Some(e("F3")),
            "F1 is full: on to the next place"
        );
        assert_eq!(
            parking.hold_nearest(&net, 3, e("F0")),
            None,
            "every place is full: the vehicle cruises"
        );
        let usage = parking.usage();
        assert_eq!((usage.spaces, usage.peak_spaces_held), (3, 3));
        assert_eq!(usage.peak_place_fill, 1.0);
        assert_eq!(usage.searches_without_space, 1);

        // Vehicle 0 is dispatched: its space is free for vehicle 3.
        parking.release(0);
        assert_eq!(parking.held_edge(0), None);
        assert_eq!(parking.hold_nearest(&net, 3, e("F0")), Some(e("F1")));
        // A vehicle looking again gives up its own space first: it may take it back, and
        // it never holds two.
        assert_eq!(parking.hold_nearest(&net, 3, e("F0")), Some(e("F1")));
        assert_eq!(parking.held, vec![2, 1]);
        assert!(
            parking
                .held
                .iter()
                .zip(&parking.spaces)
                .all(|(h, s)| h <= s)
        );
    }

    #[test]
    fn a_vehicle_standing_at_a_free_place_takes_it_and_places_out_of_reach_are_not_used() {
        let net = line();
        let e = |id: &str| net.edge_idx(id).unwrap();
        let mut parking = Parking::new(&net, &places(&[("F4", 1), ("B0", 1)]), 2);
        assert_eq!(
            parking.hold_nearest(&net, 0, e("B0")),
            Some(e("B0")),
            "where it stands"
        );
        // From F0 the only other place, F4, is 3 streets (30 s) on: within 300 s.
        assert_eq!(parking.hold_nearest(&net, 1, e("F0")), Some(e("F4")));

        // Five minutes' radius: with every street at 200 s instead of 10 s, F4 is 600 s
        // from F0 (the end of F0 to the start of F4: three streets) and out of reach.
        let mut far = Parking::new(&net, &places(&[("F4", 1)]), 1);
        let slow: Vec<(EdgeIdx, f64)> = (0..net.edges().len() as u32)
            .map(|i| (EdgeIdx(i), 200.0))
            .collect();
        far.weights = EdgeWeights::with_live_times(&net, &slow).unwrap();
        assert_eq!(far.hold_nearest(&net, 0, e("F0")), None);
    }
}

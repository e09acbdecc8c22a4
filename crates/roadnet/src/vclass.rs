//! SUMO vehicle classes and lane permissions.

/// SUMO's vehicle classes, in a fixed order so a lane's permissions fit one bitmask.
pub const VEHICLE_CLASSES: &[&str] = &[
    "private",
    "emergency",
    "authority",
    "army",
    "vip",
    "pedestrian",
    "passenger",
    "hov",
    "taxi",
    "bus",
    "coach",
    "delivery",
    "truck",
    "trailer",
    "motorcycle",
    "moped",
    "bicycle",
    "evehicle",
    "tram",
    "rail_urban",
    "rail",
    "rail_electric",
    "rail_fast",
    "ship",
    "container",
    "cable_car",
    "subway",
    "aircraft",
    "wheelchair",
    "scooter",
    "drone",
    "custom1",
    "custom2",
];

/// The set of vehicle classes allowed on a lane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Permissions(u64);

impl Permissions {
    pub const ALL: Self = Self((1 << VEHICLE_CLASSES.len()) - 1);
    pub const NONE: Self = Self(0);

    /// Parses SUMO's `allow`/`disallow` attributes; `None` when a class name is unknown.
    pub fn from_attributes(
        allow: Option<&str>,
        disallow: Option<&str>,
    ) -> Result<Self, crate::UnknownVehicleClass> {
        match (allow, disallow) {
            (Some(allow), _) => Self::parse_list(allow),
            (None, Some(disallow)) => Ok(Self(Self::ALL.0 & !Self::parse_list(disallow)?.0)),
            (None, None) => Ok(Self::ALL),
        }
    }

    fn parse_list(list: &str) -> Result<Self, crate::UnknownVehicleClass> {
        let mut bits = 0u64;
        for name in list.split_whitespace() {
            match name {
                "all" => bits = Self::ALL.0,
                // Removed or aliased classes of older SUMO versions.
                "ignoring" | "custom" => {}
                _ => {
                    bits |= 1
                        << class_index(name)
                            .ok_or_else(|| crate::UnknownVehicleClass(name.to_owned()))?
                }
            }
        }
        Ok(Self(bits))
    }

    pub fn allows(self, class: VehicleClass) -> bool {
        self.0 & (1 << class.0) != 0
    }

    /// Names of the allowed classes.
    pub fn classes(self) -> impl Iterator<Item = &'static str> {
        VEHICLE_CLASSES
            .iter()
            .enumerate()
            .filter(move |(i, _)| self.0 & (1 << i) != 0)
            .map(|(_, n)| *n)
    }
}

fn class_index(name: &str) -> Option<u8> {
    VEHICLE_CLASSES
        .iter()
        .position(|c| *c == name)
        .map(|i| i as u8)
}

/// One SUMO vehicle class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct VehicleClass(u8);

impl VehicleClass {
    pub const PASSENGER: Self = Self(6);
    pub const TAXI: Self = Self(8);

    pub fn parse(name: &str) -> Option<Self> {
        class_index(name).map(Self)
    }

    pub fn name(self) -> &'static str {
        VEHICLE_CLASSES[self.0 as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_name_their_classes() {
        assert_eq!(VehicleClass::PASSENGER.name(), "passenger");
        assert_eq!(VehicleClass::TAXI.name(), "taxi");
    }

    #[test]
    fn allow_and_disallow_lists() {
        let p = Permissions::from_attributes(Some("taxi bus"), None).unwrap();
        assert!(p.allows(VehicleClass::TAXI) && !p.allows(VehicleClass::PASSENGER));
        let p = Permissions::from_attributes(None, Some("pedestrian taxi")).unwrap();
        assert!(!p.allows(VehicleClass::TAXI) && p.allows(VehicleClass::PASSENGER));
        assert_eq!(
            Permissions::from_attributes(None, None).unwrap(),
            Permissions::ALL
        );
        assert!(Permissions::from_attributes(Some("hovercraft"), None).is_err());
        assert_eq!(
            Permissions::from_attributes(Some("bus"), None)
                .unwrap()
                .classes()
                .collect::<Vec<_>>(),
            ["bus"]
        );
    }
}

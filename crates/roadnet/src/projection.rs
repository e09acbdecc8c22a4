//! The `<location>` of a SUMO network: network coordinates = projected coordinates + netOffset.
use crate::Point;
use crate::error::QueryError;
use proj4rs::proj::Proj;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LonLat {
    pub lon: f64,
    pub lat: f64,
}

/// Converts between network coordinates and WGS84 longitude/latitude.
pub struct Projection {
    net_offset: Point,
    definition: String,
    projected: Proj,
    wgs84: Proj,
}

impl std::fmt::Debug for Projection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Projection")
            .field("net_offset", &self.net_offset)
            .field("definition", &self.definition)
            .finish()
    }
}

impl Projection {
    /// From the `netOffset` and `projParameter` attributes; `Ok(None)` for an unprojected
    /// network (`projParameter="!"` or absent), as netgenerate writes.
    pub(crate) fn from_location(
        net_offset: Option<&str>,
        proj: Option<&str>,
    ) -> Result<Option<Self>, String> {
        let Some(definition) = proj.map(str::trim).filter(|p| !p.is_empty() && *p != "!") else {
            return Ok(None);
        };
        let net_offset = match net_offset {
            Some(raw) => {
                let mut it = raw.split(',').map(|v| v.trim().parse::<f64>());
                match (it.next(), it.next()) {
                    (Some(Ok(x)), Some(Ok(y))) => Point { x, y },
                    _ => return Err(format!("attribute 'netOffset' is not an x,y pair: '{raw}'")),
                }
            }
            None => Point { x: 0.0, y: 0.0 },
        };
        let projected = Proj::from_proj_string(definition)
            .map_err(|e| format!("unsupported projParameter '{definition}': {e}"))?;
        let wgs84 = Proj::from_proj_string("+proj=longlat +ellps=WGS84 +datum=WGS84 +no_defs")
            .map_err(|e| format!("cannot build the WGS84 projection: {e}"))?;
        Ok(Some(Self {
            net_offset,
            definition: definition.to_owned(),
            projected,
            wgs84,
        }))
    }

    pub fn definition(&self) -> &str {
        &self.definition
    }

    pub fn to_lon_lat(&self, p: Point) -> Result<LonLat, QueryError> {
        let mut xyz = (p.x - self.net_offset.x, p.y - self.net_offset.y, 0.0);
        proj4rs::transform::transform(&self.projected, &self.wgs84, &mut xyz)
            .map_err(|e| QueryError::Projection(e.to_string()))?;
        Ok(LonLat {
            lon: xyz.0.to_degrees(),
            lat: xyz.1.to_degrees(),
        })
    }

    pub fn from_lon_lat(&self, ll: LonLat) -> Result<Point, QueryError> {
        let mut xyz = (ll.lon.to_radians(), ll.lat.to_radians(), 0.0);
        proj4rs::transform::transform(&self.wgs84, &self.projected, &mut xyz)
            .map_err(|e| QueryError::Projection(e.to_string()))?;
        Ok(Point {
            x: xyz.0 + self.net_offset.x,
            y: xyz.1 + self.net_offset.y,
        })
    }
}

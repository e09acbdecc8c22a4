//! The commands the loop uses: taxis, targets, stops, routes, travel times, lists, subscriptions.
use super::*;

impl TraciClient {
    /// Open taxi reservations; with `only_new`, each is returned once.
    pub fn taxi_reservations(&mut self, only_new: bool) -> Result<Vec<Reservation>> {
        let parameter = Payload::default().typed_int(i32::from(only_new));
        match self.get_with(
            ids::CMD_GET_PERSON_VARIABLE,
            ids::VAR_TAXI_RESERVATIONS,
            "",
            parameter,
        )? {
            Value::Compound(items) => items.into_iter().map(Reservation::from_value).collect(),
            other => Err(TraciError::Protocol(format!(
                "expected a compound of reservations, got {other:?}"
            ))),
        }
    }

    /// Sends `taxi` to serve `reservations`: one id means pickup then drop-off; several must
    /// each appear twice, in pickup/drop-off order (ride sharing).
    pub fn dispatch_taxi(&mut self, taxi: &str, reservations: &[&str]) -> Result<()> {
        self.set(
            ids::CMD_SET_VEHICLE_VARIABLE,
            ids::CMD_TAXI_DISPATCH,
            taxi,
            Payload::default().typed_string_list(reservations),
        )
    }

    /// Reroutes `vehicle` to end on `edge` (rebalancing).
    pub fn change_target(&mut self, vehicle: &str, edge: &str) -> Result<()> {
        self.set(
            ids::CMD_SET_VEHICLE_VARIABLE,
            ids::CMD_CHANGETARGET,
            vehicle,
            Payload::default().typed_string(edge),
        )
    }

    /// Adds a parking stop of `duration_s` at `pos_m` on lane 0 of `edge` (a rebalancing target).
    pub fn set_parking_stop(
        &mut self,
        vehicle: &str,
        edge: &str,
        pos_m: f64,
        duration_s: f64,
    ) -> Result<()> {
        let value = Payload::default()
            .compound(7)
            .typed_string(edge)
            .typed_double(pos_m)
            .typed_byte(0)
            .typed_double(duration_s)
            .typed_byte(ids::STOP_PARKING)
            .typed_double(ids::INVALID_DOUBLE)
            .typed_double(ids::INVALID_DOUBLE);
        self.set(ids::CMD_SET_VEHICLE_VARIABLE, ids::CMD_STOP, vehicle, value)
    }

    /// Ends the current stop of `vehicle`.
    pub fn resume(&mut self, vehicle: &str) -> Result<()> {
        self.set(
            ids::CMD_SET_VEHICLE_VARIABLE,
            ids::CMD_RESUME,
            vehicle,
            Payload::default().compound(0),
        )
    }

    /// Removes a person from the simulation (a rejected request).
    pub fn remove_person(&mut self, person: &str) -> Result<()> {
        self.set(
            ids::CMD_SET_PERSON_VARIABLE,
            ids::REMOVE,
            person,
            Payload::default().typed_byte(ids::REMOVE_VAPORIZED),
        )
    }

    /// The edges of `vehicle`'s route and its index on it.
    pub fn route(&mut self, vehicle: &str) -> Result<(Vec<String>, usize)> {
        let edges = match self.vehicle_variable(vehicle, ids::VAR_EDGES)? {
            Value::StringList(l) => l,
            other => {
                return Err(TraciError::Protocol(format!(
                    "route is not a string list: {other:?}"
                )));
            }
        };
        let index = match self.vehicle_variable(vehicle, ids::VAR_ROUTE_INDEX)? {
            Value::Int(i) => usize::try_from(i).unwrap_or(0),
            other => {
                return Err(TraciError::Protocol(format!(
                    "route index is not an integer: {other:?}"
                )));
            }
        };
        Ok((edges, index))
    }

    /// SUMO's current estimate of the time to traverse `edge`, seconds.
    pub fn edge_travel_time(&mut self, edge: &str) -> Result<f64> {
        self.get(
            ids::CMD_GET_EDGE_VARIABLE,
            ids::VAR_CURRENT_TRAVELTIME,
            edge,
        )?
        .as_f64()
        .ok_or_else(|| TraciError::Protocol("edge travel time is not a number".into()))
    }

    /// SUMO's own estimate of the fastest trip from the start of `from` to the end of `to`
    /// for a vehicle of `vtype` leaving now, seconds, with the live (aggregated) travel
    /// times its rerouting device keeps; `None` when SUMO finds no route.
    pub fn find_route_time(&mut self, from: &str, to: &str, vtype: &str) -> Result<Option<f64>> {
        let parameter = Payload::default()
            .compound(5)
            .typed_string(from)
            .typed_string(to)
            .typed_string(vtype)
            .typed_double(-1.0)
            .typed_int(ids::ROUTING_MODE_AGGREGATED);
        // The answer is a stage: type, vType, line, destStop, edges, travelTime, cost, …
        match self.get_with(ids::CMD_GET_SIM_VARIABLE, ids::FIND_ROUTE, "", parameter)? {
            Value::Compound(items) => match (items.get(4), items.get(5)) {
                (Some(Value::StringList(edges)), Some(Value::Double(t))) => {
                    Ok((!edges.is_empty() && t.is_finite() && *t >= 0.0).then_some(*t))
                }
                _ => Err(TraciError::Protocol(format!(
                    "findRoute answered {items:?}"
                ))),
            },
            other => Err(TraciError::Protocol(format!(
                "findRoute answered {other:?}"
            ))),
        }
    }

    pub fn vehicle_variable(&mut self, vehicle: &str, variable: u8) -> Result<Value> {
        self.get(ids::CMD_GET_VEHICLE_VARIABLE, variable, vehicle)
    }

    pub fn sim_time(&mut self) -> Result<f64> {
        self.get(ids::CMD_GET_SIM_VARIABLE, ids::VAR_TIME, "")?
            .as_f64()
            .ok_or_else(|| TraciError::Protocol("simulation time is not a number".into()))
    }

    fn sim_list(&mut self, variable: u8) -> Result<Vec<String>> {
        match self.get(ids::CMD_GET_SIM_VARIABLE, variable, "")? {
            Value::StringList(list) => Ok(list),
            other => Err(TraciError::Protocol(format!(
                "expected a string list, got {other:?}"
            ))),
        }
    }

    /// Vehicles that departed in the last step.
    pub fn departed(&mut self) -> Result<Vec<String>> {
        self.sim_list(ids::VAR_DEPARTED_VEHICLES_IDS)
    }

    /// Vehicles that arrived in the last step.
    pub fn arrived(&mut self) -> Result<Vec<String>> {
        self.sim_list(ids::VAR_ARRIVED_VEHICLES_IDS)
    }

    /// Vehicles SUMO started teleporting in the last step (stuck past `--time-to-teleport`).
    pub fn teleporting(&mut self) -> Result<Vec<String>> {
        self.sim_list(ids::VAR_TELEPORT_STARTING_VEHICLES_IDS)
    }

    /// Subscribes to `variables` of `vehicle`; returns the current values, which SUMO sends
    /// with the subscription (later values arrive with each [`step`](Self::step)).
    pub fn subscribe_vehicle(
        &mut self,
        vehicle: &str,
        variables: &[u8],
    ) -> Result<SubscriptionResult> {
        let mut payload = Payload::default()
            .double(0.0)
            .double(f64::MAX)
            .string(vehicle)
            .ubyte(variables.len() as u8);
        for v in variables {
            payload = payload.ubyte(*v);
        }
        let reply = self.call(ids::CMD_SUBSCRIBE_VEHICLE_VARIABLE, payload)?;
        read_subscription(&mut Cursor {
            data: &reply,
            pos: 0,
        })
    }

    /// Ends the simulation and waits for SUMO to exit.
    pub fn close(mut self) -> Result<()> {
        self.call(ids::CMD_CLOSE, Payload::default())?;
        if let Some(mut child) = self.child.take() {
            child.wait()?;
        }
        Ok(())
    }
}

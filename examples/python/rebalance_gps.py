#!/usr/bin/env python3
"""An operator backend's call to STAR's Rebalance, with its vehicles and requests by GPS.

The service map-matches every WGS84 point onto the road network it serves (the nearest
drivable edge, in the heading's direction when one is given) and answers each decision
with its target as an edge and as a WGS84 point. Stubs come from the repository's protos:

    python -m grpc_tools.protoc -I proto/proto --python_out=STUBS --grpc_python_out=STUBS \
        proto/proto/star/v1/*.proto
    PYTHONPATH=STUBS python examples/python/rebalance_gps.py --target 127.0.0.1:50053 \
        --vehicle taxi1,40.7075,-74.0113,90 --vehicle taxi2,40.7128,-74.0060 \
        --request r1,40.7090,-74.0100,40.7200,-74.0000 --policy random

Prints one JSON object per decision; on an error, the gRPC status and message on stderr
and exit code 1. STAR_AUTH_TOKEN (if set) is sent as the bearer token.
"""
import argparse
import json
import os
import sys

import grpc

from star.v1 import common_pb2, policy_pb2, policy_pb2_grpc


def point(lat, lon, heading=None):
    p = common_pb2.GeoPoint(lat=float(lat), lon=float(lon))
    if heading is not None:
        p.heading_deg = float(heading)
    return common_pb2.Position(point=p)


def vehicle(spec):
    """ID,LAT,LON[,HEADING]"""
    fields = spec.split(",")
    if len(fields) not in (3, 4):
        raise argparse.ArgumentTypeError(f"--vehicle {spec!r}: expected ID,LAT,LON[,HEADING]")
    vid, lat, lon, *heading = fields
    return policy_pb2.IdleVehicle(
        vehicle_id=vid, position=point(lat, lon, *heading), idle_time_s=600.0
    )


def request(spec):
    """ID,PICKUP_LAT,PICKUP_LON,DROPOFF_LAT,DROPOFF_LON"""
    fields = spec.split(",")
    if len(fields) != 5:
        raise argparse.ArgumentTypeError(
            f"--request {spec!r}: expected ID,PICKUP_LAT,PICKUP_LON,DROPOFF_LAT,DROPOFF_LON"
        )
    rid, plat, plon, dlat, dlon = fields
    return common_pb2.Request(
        id=rid, request_time_s=0.0, pickup=point(plat, plon), dropoff=point(dlat, dlon)
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--target", required=True, help="HOST:PORT of a running `star policy`")
    parser.add_argument("--vehicle", type=vehicle, action="append", required=True)
    parser.add_argument("--request", type=request, action="append", default=[])
    parser.add_argument("--policy", default="random",
                        help="none, random, or a learned kind the service serves (ha needs recent volumes)")
    parser.add_argument("--now", type=float, default=600.0, help="simulation time, seconds")
    parser.add_argument("--timeout", type=float, default=5.0, help="deadline, seconds")
    args = parser.parse_args()

    call = policy_pb2.RebalanceRequest(
        run_id="operator", now_s=args.now, policy=args.policy,
        vehicles=args.vehicle, open_requests=args.request,
    )
    metadata = []
    token = os.environ.get("STAR_AUTH_TOKEN")
    if token:
        metadata.append(("authorization", f"Bearer {token}"))
    with grpc.insecure_channel(args.target) as channel:
        stub = policy_pb2_grpc.RebalancingPolicyStub(channel)
        try:
            reply = stub.Rebalance(call, timeout=args.timeout, metadata=metadata)
        except grpc.RpcError as e:
            print(f"{e.code().name}: {e.details()}", file=sys.stderr)
            return 1
    for d in reply.decisions:
        print(json.dumps({
            "vehicle": d.vehicle_id,
            "target_region": d.target_region,
            "target_edge": d.target_edge_id,
            "target_lat": d.target_point.lat if d.HasField("target_point") else None,
            "target_lon": d.target_point.lon if d.HasField("target_point") else None,
            "policy": reply.policy,
        }))
    return 0


if __name__ == "__main__":
    sys.exit(main())

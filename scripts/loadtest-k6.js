// k6's side of scripts/loadtest-crosscheck.sh: the same Rebalance message as `star loadtest`
// (PAYLOAD_JSON, written from its --payload-out), sent at RATE calls/s for DURATION by
// k6's own open-loop executor to TARGET (HOST:PORT, plaintext).
import grpc from 'k6/net/grpc';
import { check } from 'k6';

const client = new grpc.Client();
client.load([__ENV.PROTO_DIR], 'star/v1/policy.proto');
const payload = JSON.parse(open(__ENV.PAYLOAD_JSON));

export const options = {
  scenarios: {
    load: {
      executor: 'constant-arrival-rate',
      rate: Number(__ENV.RATE),
      timeUnit: '1s',
      duration: __ENV.DURATION,
      preAllocatedVUs: 4,
      maxVUs: 32,
    },
  },
  summaryTrendStats: ['med', 'p(90)', 'p(99)', 'max'],
};

let connected = false;

export default function () {
  if (!connected) {
    client.connect(__ENV.TARGET, { plaintext: true });
    connected = true;
  }
  const res = client.invoke('star.v1.RebalancingPolicy/Rebalance', payload);
  check(res, { 'status is OK': (r) => r && r.status === grpc.StatusOK });
}

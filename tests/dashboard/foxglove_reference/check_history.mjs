// The Foxglove WebSocket protocol's reference client (@foxglove/ws-protocol)
// against a running wns-dashboard: it must advertise wns_track_history and
// wns_smoothed_track with JSON encoding, and a subscriber of the smoothed
// channel must get one frame per wearer with the track from its first step.
// usage: node check_history.mjs PORT DEVICE POINTS
import wsProtocol from "@foxglove/ws-protocol";  // a CommonJS package
import { WebSocket } from "ws";

const { FoxgloveClient } = wsProtocol;

const [port, device, points] = process.argv.slice(2);
const fail = (why) => {
  console.error("FAIL: " + why);
  process.exit(1);
};
setTimeout(() => fail("no smoothed track within 15 s"), 15000);
const client = new FoxgloveClient({
  ws: new WebSocket(`ws://127.0.0.1:${port}/`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]),
});
const decoder = new TextDecoder();
let smoothedSubscription = -1;
client.on("advertise", (channels) => {
  const topics = channels.map((c) => c.topic);
  for (const t of ["wns_track_history", "wns_smoothed_track"]) {
    if (!topics.includes(t)) fail(`${t} not advertised (${topics.join(", ")})`);
  }
  const smoothed = channels.find((c) => c.topic === "wns_smoothed_track");
  if (smoothed.encoding !== "json" || smoothed.schemaName !== "wns.dashboard.TrackHistory") {
    fail(`wns_smoothed_track is ${smoothed.encoding} ${smoothed.schemaName}`);
  }
  JSON.parse(smoothed.schema);  // a JSON Schema
  smoothedSubscription = client.subscribe(smoothed.id);
});
client.on("message", ({ subscriptionId, data }) => {
  if (subscriptionId !== smoothedSubscription) return;
  const h = JSON.parse(decoder.decode(data));
  if (h.device_id !== device) fail(`a track of ${h.device_id}, expected ${device}`);
  if (h.points.length !== Number(points)) fail(`${h.points.length} points, expected ${points}`);
  if (h.points[0].step !== 1) fail(`the track starts at step ${h.points[0].step}`);
  for (let i = 1; i < h.points.length; ++i) {
    if (!(h.points[i].step > h.points[i - 1].step)) fail(`steps out of order at point ${i}`);
  }
  console.log(`reference client: ${h.device_id}'s smoothed track, ${h.points.length} points from step 1`);
  process.exit(0);
});
client.on("error", (e) => fail("client error: " + (e && e.message ? e.message : e)));

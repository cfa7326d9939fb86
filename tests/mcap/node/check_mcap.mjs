// Independent check of our MCAP files: @mcap/core reads each file (stream
// reader: every record; indexed reader: summary, chunk indexes, message
// indexes), lists channels and schemas, and @foxglove/omgidl-serialization
// decodes every NavPose from the omgidl schema text we stored.
// usage: node check_mcap.mjs [--expect-poses N] FILE...
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { readFile } from "node:fs/promises";

const args = process.argv.slice(2);
let expectPoses = -1;
if (args[0] === "--expect-poses") {
  expectPoses = Number(args[1]);
  args.splice(0, 2);
}
const decompressHandlers = await loadDecompressHandlers();
const readers = new Map();
let failures = 0;
const fail = (file, what) => {
  console.error(`FAIL ${file}: ${what}`);
  failures += 1;
};

for (const file of args) {
  const bytes = new Uint8Array(await readFile(file));
  // 1. Stream reader: every record in order, CRCs checked by @mcap/core.
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const schemas = new Map();
  const channels = new Map();
  const counts = new Map();
  let poses = 0;
  let record;
  try {
    while ((record = stream.nextRecord())) {
      if (record.type === "Schema") schemas.set(record.id, record);
      if (record.type === "Channel") channels.set(record.id, record);
      if (record.type === "Message") {
        counts.set(record.channelId, (counts.get(record.channelId) ?? 0) + 1);
        const channel = channels.get(record.channelId);
        const schema = schemas.get(channel.schemaId);
        if (schema.encoding !== "omgidl" || channel.messageEncoding !== "cdr") {
          fail(file, `channel ${channel.topic}: ${schema.encoding}/${channel.messageEncoding}`);
          continue;
        }
        if (schema.name === "wns::msg::NavPose") {
          const reader = readers.get(schema.id) ?? makeReader(schema);
          const pose = reader.readMessage(record.data);
          poses += 1;
          if (pose.device_id !== "wearer-7" || pose.gps_week !== 2200 || pose.satellites_used !== 5 ||
              Math.abs(pose.t_s - (100.5 + Number(pose.step_index) - 1)) > 1e-9 ||
              Math.abs(pose.position_covariance_m2[3] - 9.0) > 1e-12) {
            fail(file, `pose decoded wrong: ${JSON.stringify(pose, (k, v) => (typeof v === "bigint" ? Number(v) : v))}`);
          }
        }
      }
    }
    if (!stream.done()) fail(file, "the stream reader did not reach the footer");
  } catch (e) {
    fail(file, `stream reader: ${e.message}`);
    continue;
  }
  // 2. Indexed reader: summary, chunk indexes, message indexes.
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  let indexed = 0;
  try {
    const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
    for await (const message of reader.readMessages()) {
      indexed += 1;
      if (message.data.length === 0) fail(file, "empty message");
    }
    const total = [...counts.values()].reduce((a, b) => a + b, 0);
    if (indexed !== total) fail(file, `indexed reader found ${indexed} messages, stream reader ${total}`);
    if (reader.statistics && Number(reader.statistics.messageCount) !== total) {
      fail(file, `statistics say ${reader.statistics.messageCount} messages, found ${total}`);
    }
  } catch (e) {
    fail(file, `indexed reader: ${e.message}`);
    continue;
  }
  const list = [...channels.values()]
    .map((c) => `${c.topic} [${schemas.get(c.schemaId)?.name}] ${counts.get(c.id) ?? 0} msgs`)
    .join(", ");
  console.log(`ok ${file}: ${list}; ${poses} NavPose decoded`);
  if (expectPoses >= 0 && poses !== expectPoses) fail(file, `expected ${expectPoses} NavPose messages, decoded ${poses}`);
}

function makeReader(schema) {
  const text = new TextDecoder().decode(schema.data);
  const reader = new MessageReader(schema.name, parseIDL(text));
  readers.set(schema.id, reader);
  return reader;
}

process.exit(failures === 0 ? 0 : 1);

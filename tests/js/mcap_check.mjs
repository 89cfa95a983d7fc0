// An independent reader of a fourlegs match log: @mcap/core (the MCAP project's TypeScript
// library) reads the file twice, front to back checking every CRC and through its summary and
// indexes as Foxglove does, and @foxglove/omgidl-serialization decodes one message of every
// channel with the schema the file carries. Usage:
//   node mcap_check.mjs FILE [EXPECTED.json]
// EXPECTED.json, when given, holds {"topic": count, ...} from fourlegs' own reader.
// Prints a JSON summary; exits 1 naming the first disagreement.
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { decompress } from "fzstd";
import { open, readFile } from "node:fs/promises";

const [file, expectedPath] = process.argv.slice(2);
if (!file) {
  console.error("usage: node mcap_check.mjs FILE [EXPECTED.json]");
  process.exit(2);
}
const decompressHandlers = {
  zstd: (buffer, size) => {
    const out = decompress(buffer, new Uint8Array(Number(size)));
    return out;
  },
};
function fail(what) {
  console.error(`mcap_check: ${file}: ${what}`);
  process.exit(1);
}

// 1. Front to back, every CRC checked.
const streamCounts = {};
let sawDataEnd = false;
let sawFooter = false;
{
  const channels = new Map();
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(await readFile(file));
  for (let record; (record = reader.nextRecord()); ) {
    if (record.type === "Channel") {
      channels.set(record.id, record.topic);
      streamCounts[record.topic] ??= 0;
    }
    if (record.type === "Message") {
      const topic = channels.get(record.channelId);
      if (topic === undefined) fail(`a message on channel ${record.channelId} before its channel record`);
      streamCounts[topic] = (streamCounts[topic] ?? 0) + 1;
    }
    if (record.type === "DataEnd") sawDataEnd = true;
    if (record.type === "Footer") sawFooter = true;
  }
  if (!reader.done()) fail(`the stream reader stopped with ${reader.bytesRemaining()} bytes unread`);
  if (!sawDataEnd || !sawFooter) fail("no data end or footer record");
}

// 2. Through the summary and the indexes, as Foxglove opens a file.
const handle = await open(file, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, size) => {
    const buffer = new Uint8Array(Number(size));
    const { bytesRead } = await handle.read(buffer, 0, Number(size), Number(offset));
    if (bytesRead !== Number(size)) throw new Error(`short read at ${offset}`);
    return buffer;
  },
};
const indexed = await McapIndexedReader.Initialize({ readable, decompressHandlers });
const statistics = indexed.statistics;
if (!statistics) fail("no statistics record in the summary");
const streamTotal = Object.values(streamCounts).reduce((a, b) => a + b, 0);
if (statistics.messageCount !== BigInt(streamTotal))
  fail(`statistics count ${statistics.messageCount} messages, the file holds ${streamTotal}`);
if (indexed.chunkIndexes.length !== statistics.chunkCount) fail("chunk index count differs from the statistics");

const readers = new Map();
for (const [id, channel] of indexed.channelsById) {
  const schema = indexed.schemasById.get(channel.schemaId);
  if (!schema || schema.encoding !== "omgidl" || channel.messageEncoding !== "cdr")
    fail(`channel ${channel.topic} is not omgidl/cdr`);
  const text = new TextDecoder().decode(schema.data);
  readers.set(id, new MessageReader(schema.name, parseIDL(text)));
  const counted = statistics.channelMessageCounts.get(id) ?? 0n;
  if (counted !== BigInt(streamCounts[channel.topic] ?? 0))
    fail(`statistics count ${counted} on ${channel.topic}, the file holds ${streamCounts[channel.topic] ?? 0}`);
}

const indexedCounts = {};
const decoded = {};
let lastTime = -1n;
for await (const message of indexed.readMessages({ validateCrcs: true })) {
  const topic = indexed.channelsById.get(message.channelId).topic;
  indexedCounts[topic] = (indexedCounts[topic] ?? 0) + 1;
  if (message.logTime < lastTime) fail(`the indexed reader went back in time at ${message.logTime}`);
  lastTime = message.logTime;
  if (!(topic in decoded)) {
    const value = readers.get(message.channelId).readMessage(message.data);
    // Every contract carries its frame: the log time is that frame at 30 frames a second.
    const frame = value.header.frame;
    if (message.logTime !== (BigInt(frame) * 1000000000n) / 30n)
      fail(`${topic}: log time ${message.logTime} is not frame ${frame} at 30 Hz`);
    decoded[topic] = value;
  }
}
for (const [topic, count] of Object.entries(streamCounts)) {
  if ((indexedCounts[topic] ?? 0) !== count)
    fail(`the indexes give ${indexedCounts[topic] ?? 0} messages on ${topic}, the data section ${count}`);
}

const world = decoded["sim/world"];
if (world) {
  if (world.robots.length !== 8) fail(`sim/world holds ${world.robots.length} robots, not 8`);
  if (Math.abs(world.ball.x_cm) > 400 || Math.abs(world.ball.y_cm) > 300) fail("sim/world's ball is off the field");
}
const team = decoded["team/message"];
if (team && team.header.sender.kind !== 2) fail("team/message is not from a robot agent (ProcessKind 2)");

if (expectedPath) {
  const expected = JSON.parse(await readFile(expectedPath, "utf8"));
  for (const [topic, count] of Object.entries(expected)) {
    if ((streamCounts[topic] ?? 0) !== count)
      fail(`fourlegs' reader counts ${count} messages on ${topic}, @mcap/core ${streamCounts[topic] ?? 0}`);
  }
}
await handle.close();
console.log(
  JSON.stringify({
    messages: streamTotal,
    chunks: statistics.chunkCount,
    topics: streamCounts,
    decoded: Object.keys(decoded),
    world_frame: world ? world.header.frame : null,
  }),
);

// Reads a tactus run.mcap with @mcap/core (an independent MCAP reader) and checks what a
// Foxglove user would rely on:
//   node read_mcap.mjs RUN_DIR
// - the file parses record by record to the footer and the trailing magic;
// - the data end's CRC-32 equals one computed here over the data section (@foxglove/crc);
// - the schemas foxglove.FrameTransform, foxglove.PointCloud, tactus.Wrench, tactus.State
//   on /tf, /contacts, /contacts/all, /wrench, /state, every message valid JSON, times
//   non-decreasing;
// - the /contacts clouds (the new points of each second) add up to the rows of contacts.csv;
//   the /contacts/all cloud holds every row, its first point equal to the CSV's within
//   1e-6 m; /wrench has one message per row of log.csv.
// Prints a summary line; exits 1 on the first failure.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { McapStreamReader } from '@mcap/core';
import { crc32 } from '@foxglove/crc';

function fail(message) {
  console.log(`read_mcap: FAILED: ${message}`);
  process.exit(1);
}

const dir = process.argv[2];
if (!dir) {
  console.error('usage: node read_mcap.mjs RUN_DIR');
  process.exit(2);
}
const bytes = new Uint8Array(readFileSync(join(dir, 'run.mcap')));
const reader = new McapStreamReader();
reader.append(bytes);
const schemas = new Map();
const channels = new Map();
const counts = new Map();
const lastTime = new Map();
let lastCloud = null;
let newPoints = 0;
let footer = false;
let dataEnd = null;
for (let record; (record = reader.nextRecord());) {
  switch (record.type) {
    case 'Schema':
      schemas.set(record.id, record);
      break;
    case 'Channel':
      channels.set(record.id, record);
      break;
    case 'Message': {
      const channel = channels.get(record.channelId);
      if (!channel) fail(`message on unknown channel ${record.channelId}`);
      const topic = channel.topic;
      counts.set(topic, (counts.get(topic) ?? 0) + 1);
      if (record.logTime < (lastTime.get(topic) ?? 0n)) fail(`${topic}: log time goes back`);
      lastTime.set(topic, record.logTime);
      let message;
      try {
        message = JSON.parse(new TextDecoder().decode(record.data));
      } catch (e) {
        fail(`${topic}: message ${counts.get(topic)} is not JSON: ${e.message}`);
      }
      if (topic === '/contacts') newPoints += Buffer.from(message.data, 'base64').length / message.point_stride;
      if (topic === '/contacts/all') lastCloud = message;
      if (topic === '/tf' && !(message.translation && message.rotation && message.child_frame_id))
        fail('/tf: not a FrameTransform');
      break;
    }
    case 'DataEnd':
      dataEnd = record;
      break;
    case 'Footer':
      footer = true;
      break;
    default:
      break;
  }
}
if (!reader.done()) fail(`the reader stopped before the end (${reader.bytesRemaining()} bytes left)`);
if (!footer || !dataEnd) fail('no footer or no data end record');
// The data end record is the last 9 + 4 bytes before the footer (9 + 20) and the magic (8).
const dataEndOffset = bytes.length - 8 - (9 + 20) - (9 + 4);
if (bytes[dataEndOffset] !== 0x0f) fail('the data end record is not where expected');
const crc = crc32(bytes.subarray(0, dataEndOffset));
if (crc !== dataEnd.dataSectionCrc) fail(`data CRC ${dataEnd.dataSectionCrc} != computed ${crc}`);

const want = {
  '/tf': 'foxglove.FrameTransform',
  '/contacts': 'foxglove.PointCloud',
  '/contacts/all': 'foxglove.PointCloud',
  '/wrench': 'tactus.Wrench',
  '/state': 'tactus.State',
};
for (const [topic, schemaName] of Object.entries(want)) {
  const channel = [...channels.values()].find((c) => c.topic === topic);
  if (!channel) fail(`no channel ${topic}`);
  const schema = schemas.get(channel.schemaId);
  if (!schema || schema.name !== schemaName || schema.encoding !== 'jsonschema')
    fail(`${topic}: schema ${schema?.name} (${schema?.encoding}), want ${schemaName} (jsonschema)`);
  JSON.parse(new TextDecoder().decode(schema.data));
  if (channel.messageEncoding !== 'json') fail(`${topic}: encoding ${channel.messageEncoding}`);
  if (!(counts.get(topic) > 0)) fail(`${topic}: no messages`);
}

const csv = readFileSync(join(dir, 'contacts.csv'), 'utf8').trim().split('\n');
const rows = csv.length - 1;
const cloud = Buffer.from(lastCloud.data, 'base64');
const points = cloud.length / lastCloud.point_stride;
if (points !== rows) fail(`/contacts/all has ${points} points, contacts.csv ${rows}`);
if (newPoints !== rows) fail(`/contacts sent ${newPoints} new points in all, contacts.csv has ${rows}`);
const first = csv[1].split(',').slice(1, 4).map((v) => Number(v) / 1000);
const view = new DataView(cloud.buffer, cloud.byteOffset, cloud.byteLength);
for (let k = 0; k < 3; ++k) {
  const v = view.getFloat32(4 * k, true);
  if (Math.abs(v - first[k]) > 1e-6) fail(`first point ${k}: ${v} != ${first[k]}`);
}
const logRows = readFileSync(join(dir, 'log.csv'), 'utf8').trim().split('\n').length - 1;
if (counts.get('/wrench') !== logRows) fail(`/wrench ${counts.get('/wrench')} messages, log.csv ${logRows} rows`);

const summary = Object.entries(want).map(([t]) => `${t} ${counts.get(t)}`).join(', ');
console.log(`read_mcap: ${bytes.length} bytes, CRC ok; ${summary}; last cloud ${points} points`);

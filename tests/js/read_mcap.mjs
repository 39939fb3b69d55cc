// Reads a tactus run.mcap with @mcap/core (an independent MCAP reader) and checks what a
// Foxglove user would rely on:
//   node read_mcap.mjs RUN_DIR          a finished run
//   node read_mcap.mjs --cut RUN_DIR [KILLED_AT_S]
//                                       a run cut by a crash (SIGKILL): no summary, no footer
// A finished run:
// - McapIndexedReader opens it from its summary (it refuses a file without one): the
//   schemas, the channels, the statistics and a chunk index for every chunk; every message
//   read through the indexes with each chunk's CRC checked, zstd chunks decompressed (fzstd);
//   the statistics' counts equal the messages read, per channel;
// - McapStreamReader parses it record by record to the footer and the trailing magic, and
//   the data end's CRC-32 equals one computed here over the data section (@foxglove/crc);
// - the profile is ros2; every channel but /state is CDR with a ros2msg schema of the ROS 2
//   type it names (tf2_msgs/msg/TFMessage on /tf and /tf_static,
//   geometry_msgs/msg/WrenchStamped on /wrench, sensor_msgs/msg/JointState on
//   /joint_states, sensor_msgs/msg/PointCloud2 on /contacts and /contacts/all,
//   visualization_msgs/msg/Marker on /model), and every one of its messages decodes with
//   @foxglove/rosmsg's parser and @foxglove/rosmsg2-serialization's reader with no bytes
//   left over; /state is JSON with a JSON Schema; times are non-decreasing on each channel;
// - the messages agree with the run folder: /wrench one per row of log.csv, each force and
//   torque within 1e-4 of the row's; /tf one per row, world -> sensor, the sensor's origin
//   within 1e-6 m of the row's; /joint_states six named joints on every second row;
//   /tf_static sensor -> tip; the /contacts clouds (the new points of each second) add up to
//   the rows of contacts.csv and withdrawn.csv (points recorded, then withdrawn at the end);
//   /contacts/all holds every row of contacts.csv, each point within 1e-6 m of the CSV's;
//   /model one triangle list of whole triangles, inside the workspace.
// A cut run: the stream reader recovers every message up to the cut (it stops at a record
// cut short); the last /wrench message is at most 1 s of robot time before the kill
// (KILLED_AT_S, robot time) or, without it, before the last row of log.csv (the journal,
// flushed every 50 ms).
// Prints a summary line; exits 1 on the first failure.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { McapIndexedReader, McapStreamReader } from '@mcap/core';
import { crc32 } from '@foxglove/crc';
import { decompress } from 'fzstd';
import { parse as parseMessageDefinition } from '@foxglove/rosmsg';
import { MessageReader } from '@foxglove/rosmsg2-serialization';

function fail(message) {
  console.log(`read_mcap: FAILED: ${message}`);
  process.exit(1);
}

const cut = process.argv[2] === '--cut';
const dir = process.argv[cut ? 3 : 2];
if (!dir) {
  console.error('usage: node read_mcap.mjs [--cut] RUN_DIR');
  process.exit(2);
}
const decompressHandlers = {
  zstd: (buffer, size) => decompress(buffer, new Uint8Array(Number(size))),
};
const bytes = new Uint8Array(readFileSync(join(dir, 'run.mcap')));
const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
reader.append(bytes);
const want = {
  '/tf': 'tf2_msgs/msg/TFMessage',
  '/tf_static': 'tf2_msgs/msg/TFMessage',
  '/wrench': 'geometry_msgs/msg/WrenchStamped',
  '/joint_states': 'sensor_msgs/msg/JointState',
  '/contacts': 'sensor_msgs/msg/PointCloud2',
  '/contacts/all': 'sensor_msgs/msg/PointCloud2',
  '/model': 'visualization_msgs/msg/Marker',
  '/state': 'tactus.State',
};
const schemas = new Map();
const channels = new Map();
const readers = new Map(); // channel id -> decode(bytes)
const messages = new Map(); // topic -> decoded messages
const counts = new Map();
const lastTime = new Map();
let header = null;
let footer = null;
let dataEnd = null;

function decoderFor(channel) {
  const schema = schemas.get(channel.schemaId);
  const topic = channel.topic;
  if (!schema) fail(`${topic}: no schema ${channel.schemaId}`);
  if (!(topic in want)) fail(`an unexpected channel ${topic}`);
  if (schema.name !== want[topic]) fail(`${topic}: schema ${schema.name}, want ${want[topic]}`);
  const text = new TextDecoder().decode(schema.data);
  if (topic === '/state') {
    if (schema.encoding !== 'jsonschema' || channel.messageEncoding !== 'json')
      fail(`/state: ${schema.encoding}/${channel.messageEncoding}, want jsonschema/json`);
    JSON.parse(text);
    return (data) => JSON.parse(new TextDecoder().decode(data));
  }
  if (schema.encoding !== 'ros2msg' || channel.messageEncoding !== 'cdr')
    fail(`${topic}: ${schema.encoding}/${channel.messageEncoding}, want ros2msg/cdr`);
  const reader = new MessageReader(parseMessageDefinition(text, { ros2: true }));
  return (data) => {
    const m = reader.readMessage(data);
    if (reader.lastReadHadTrailingBytes()) fail(`${topic}: bytes left over after a message`);
    return m;
  };
}

for (let record; (record = reader.nextRecord());) {
  switch (record.type) {
    case 'Header':
      header = record;
      break;
    case 'Schema':
      schemas.set(record.id, record);
      break;
    case 'Channel': // in the data section, then again in the summary
      if (channels.has(record.id)) break;
      channels.set(record.id, record);
      readers.set(record.id, decoderFor(record));
      messages.set(record.topic, []);
      break;
    case 'Message': {
      const channel = channels.get(record.channelId);
      if (!channel) fail(`message on unknown channel ${record.channelId}`);
      const topic = channel.topic;
      counts.set(topic, (counts.get(topic) ?? 0) + 1);
      if (record.logTime < (lastTime.get(topic) ?? 0n)) fail(`${topic}: log time goes back`);
      lastTime.set(topic, record.logTime);
      let m;
      try {
        m = readers.get(record.channelId)(record.data);
      } catch (e) {
        fail(`${topic}: message ${counts.get(topic)} does not decode: ${e.message}`);
      }
      if (!cut) messages.get(topic).push(m);
      break;
    }
    case 'DataEnd':
      dataEnd = record;
      break;
    case 'Footer':
      footer = record;
      break;
    default:
      break;
  }
}
const logRows = readFileSync(join(dir, 'log.csv'), 'utf8').trim().split('\n');
if (cut) {
  if (footer) fail('--cut: the file has a footer: the run was not cut');
  const lastRow = process.argv[4] !== undefined ? Number(process.argv[4])
                                                : Number(logRows[logRows.length - 1].split(',')[0]);
  const against = process.argv[4] !== undefined ? 'the kill' : "log.csv's last row";
  const lastWrench = Number(lastTime.get('/wrench') ?? 0n) * 1e-9;
  const total = [...counts.values()].reduce((a, b) => a + b, 0);
  console.log(`read_mcap --cut: ${bytes.length} bytes, ${total} messages recovered ` +
              `(${reader.bytesRemaining()} bytes of a record cut short); last /wrench at ` +
              `${lastWrench.toFixed(3)} s, ${against} at ${lastRow.toFixed(3)} s`);
  if (!(counts.get('/wrench') > 0)) fail('--cut: no /wrench message recovered');
  if (lastWrench < lastRow - 1.0)
    fail(`--cut: the MCAP ends ${(lastRow - lastWrench).toFixed(3)} s before ${against}`);
  process.exit(0);
}
if (!reader.done()) fail(`the reader stopped before the end (${reader.bytesRemaining()} bytes left)`);
if (!footer || !dataEnd) fail('no footer or no data end record');
if (header.profile !== 'ros2') fail(`profile '${header.profile}', want ros2`);
// The data end record (9 + 4 bytes) ends where the summary starts.
const dataEndOffset = Number(footer.summaryStart) - (9 + 4);
if (bytes[dataEndOffset] !== 0x0f) fail('the data end record is not where expected');
const crc = crc32(bytes.subarray(0, dataEndOffset));
if (crc !== dataEnd.dataSectionCrc) fail(`data CRC ${dataEnd.dataSectionCrc} != computed ${crc}`);
for (const topic of Object.keys(want)) {
  if (!messages.has(topic)) fail(`no channel ${topic}`);
  if (!(counts.get(topic) > 0)) fail(`${topic}: no messages`);
}

// Against the run folder.
const near = (a, b, tol, what) => {
  if (!(Math.abs(a - b) <= tol)) fail(`${what}: ${a} != ${b} (tolerance ${tol})`);
};
const seconds = (stamp) => stamp.sec + stamp.nanosec * 1e-9;
const log = logRows.slice(1).map((r) => r.split(',').map(Number));
const wrench = messages.get('/wrench');
if (wrench.length !== log.length) fail(`/wrench ${wrench.length} messages, log.csv ${log.length} rows`);
const tf = messages.get('/tf');
if (tf.length !== log.length) fail(`/tf ${tf.length} messages, log.csv ${log.length} rows`);
for (let i = 0; i < log.length; ++i) {
  const row = log[i];
  const w = wrench[i];
  near(seconds(w.header.stamp), row[0], 1e-6, `/wrench ${i} time`);
  if (w.header.frame_id !== 'sensor') fail(`/wrench ${i}: frame ${w.header.frame_id}`);
  const values = [w.wrench.force.x, w.wrench.force.y, w.wrench.force.z,
                  w.wrench.torque.x, w.wrench.torque.y, w.wrench.torque.z];
  for (let k = 0; k < 6; ++k) near(values[k], row[4 + k], 1e-4, `/wrench ${i} component ${k}`);
  const t = tf[i].transforms;
  if (t.length !== 1 || t[0].header.frame_id !== 'world' || t[0].child_frame_id !== 'sensor')
    fail(`/tf ${i}: not world -> sensor`);
  const p = t[0].transform.translation;
  near(p.x, row[1] / 1000, 1e-6, `/tf ${i} x`);
  near(p.y, row[2] / 1000, 1e-6, `/tf ${i} y`);
  near(p.z, row[3] / 1000, 1e-6, `/tf ${i} z`);
  const q = t[0].transform.rotation;
  near(Math.hypot(q.x, q.y, q.z, q.w), 1, 1e-6, `/tf ${i} |q|`);
}
const joints = messages.get('/joint_states');
if (joints.length !== Math.ceil(log.length / 2))
  fail(`/joint_states ${joints.length} messages, want one each second row of ${log.length}`);
for (const j of joints) {
  if (j.name.join(',') !== 'joint_1,joint_2,joint_3,joint_4,joint_5,joint_6' || j.position.length !== 6)
    fail(`/joint_states: names ${j.name}, ${j.position.length} positions`);
  if (!j.position.every(Number.isFinite)) fail('/joint_states: a position is not finite');
}
const tfStatic = messages.get('/tf_static');
if (tfStatic.length !== 1 || tfStatic[0].transforms[0].child_frame_id !== 'tip')
  fail('/tf_static: not one sensor -> tip transform');
const tfStaticChannel = [...channels.values()].find((c) => c.topic === '/tf_static');
if (!/durability: 1/.test(tfStaticChannel.metadata.get('offered_qos_profiles') ?? ''))
  fail('/tf_static: not offered transient local');

function cloudPoints(cloud, topic) {
  const names = cloud.fields.map((f) => `${f.name}@${f.offset}:${f.datatype}`).join(',');
  if (names !== 'x@0:7,y@4:7,z@8:7,nx@12:7,ny@16:7,nz@20:7' || cloud.point_step !== 24 ||
      cloud.height !== 1 || cloud.row_step !== 24 * cloud.width || cloud.data.length !== cloud.row_step ||
      cloud.is_bigendian || cloud.header.frame_id !== 'world')
    fail(`${topic}: not the cloud of float32 x, y, z, nx, ny, nz in world (${names})`);
  const view = new DataView(cloud.data.buffer, cloud.data.byteOffset, cloud.data.byteLength);
  const points = [];
  for (let i = 0; i < cloud.width; ++i)
    points.push([0, 1, 2].map((k) => view.getFloat32(24 * i + 4 * k, true)));
  return points;
}
const csv = readFileSync(join(dir, 'contacts.csv'), 'utf8').trim().split('\n').slice(1);
const withdrawn = readFileSync(join(dir, 'withdrawn.csv'), 'utf8').trim().split('\n').length - 1;
let newPoints = 0;
for (const cloud of messages.get('/contacts')) newPoints += cloudPoints(cloud, '/contacts').length;
if (newPoints !== csv.length + withdrawn)
  fail(`/contacts sent ${newPoints} new points in all, contacts.csv and withdrawn.csv have ` +
       `${csv.length} + ${withdrawn}`);
const all = messages.get('/contacts/all');
if (all.length !== 1) fail(`/contacts/all: ${all.length} messages`);
const allPoints = cloudPoints(all[0], '/contacts/all');
if (allPoints.length !== csv.length) fail(`/contacts/all has ${allPoints.length} points, contacts.csv ${csv.length}`);
for (let i = 0; i < csv.length; ++i) {
  const row = csv[i].split(',').slice(1, 4).map((v) => Number(v) / 1000);
  for (let k = 0; k < 3; ++k) near(allPoints[i][k], row[k], 1e-6, `/contacts/all point ${i}`);
}
const model = messages.get('/model');
if (model.length !== 1) fail(`/model: ${model.length} messages`);
const marker = model[0];
if (marker.type !== 11 || marker.action !== 0 || marker.points.length === 0 || marker.points.length % 3 !== 0)
  fail(`/model: type ${marker.type}, action ${marker.action}, ${marker.points.length} points`);
for (const p of marker.points)
  if (!(Math.abs(p.x) < 2 && Math.abs(p.y) < 2 && p.z > -0.1 && p.z < 2)) fail(`/model: a corner at ${p.x}, ${p.y}, ${p.z}`);
if (marker.header.frame_id !== 'world') fail(`/model: frame ${marker.header.frame_id}`);

// The same file through its summary and indexes, as Foxglove opens it.
const indexed = await McapIndexedReader.Initialize({
  readable: {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  },
  decompressHandlers,
});
if (!indexed.statistics) fail('indexed: no statistics in the summary');
if (indexed.chunkIndexes.length !== indexed.statistics.chunkCount)
  fail(`indexed: ${indexed.chunkIndexes.length} chunk indexes, statistics say ${indexed.statistics.chunkCount}`);
if (indexed.chunkIndexes.some((c) => c.compression !== 'zstd')) fail('indexed: a chunk is not zstd');
for (const [id, channel] of channels)
  if (indexed.channelsById.get(id)?.topic !== channel.topic) fail(`indexed: channel ${id} differs`);
const indexedCounts = new Map();
let indexedMessages = 0;
for await (const m of indexed.readMessages({ validateCrcs: true })) {
  ++indexedMessages;
  indexedCounts.set(m.channelId, (indexedCounts.get(m.channelId) ?? 0) + 1);
}
if (BigInt(indexedMessages) !== indexed.statistics.messageCount)
  fail(`indexed: ${indexedMessages} messages read, statistics say ${indexed.statistics.messageCount}`);
for (const [id, n] of indexed.statistics.channelMessageCounts) {
  if (BigInt(indexedCounts.get(id) ?? 0) !== n)
    fail(`indexed: channel ${id}: ${indexedCounts.get(id)} read, ${n} counted`);
  if ((counts.get(channels.get(id).topic) ?? 0) !== Number(n))
    fail(`indexed: channel ${id}: the stream read ${counts.get(channels.get(id).topic)}`);
}

const summary = Object.keys(want).map((t) => `${t} ${counts.get(t)}`).join(', ');
console.log(`read_mcap: ${bytes.length} bytes, CRC ok, ${indexed.chunkIndexes.length} zstd chunks ` +
            `indexed; every message decoded; ${summary}; ${allPoints.length} contacts, ` +
            `model ${marker.points.length / 3} triangles`);

// The live view (host/live_view.h) as a Foxglove user sees it, with Foxglove's own client
// (@foxglove/ws-protocol over the `ws` WebSocket):
//   node live_view.mjs TACTUS DIR [N] [explore|teleop|replay]
// Starts `tactus explore --realtime --live 127.0.0.1:0 --live-wait 20 --max-time N --out DIR`
// (default 60: robot time paced to the wall clock, as a real rig runs), `tactus teleop
// --realtime --live ... --out DIR` (the demonstration's stylus script, N unused) or `tactus
// replay DIR --live ... --speed N` (a finished run's run.mcap played N times faster),
// connects to the port it prints, subscribes to every channel it advertises and checks:
// - every channel of run.mcap is advertised with its schema (ros2msg or jsonschema), and
//   every message decodes (@foxglove/rosmsg2-serialization for CDR, JSON.parse for JSON);
// - the stream never stalls: the first /wrench within 2 s of the run's start (the status
//   message "run started", sent once the viewer's subscriptions are in), no gap between two
//   /wrench messages over 1 s. The latency and the longest gap are printed as figures, not
//   bounded tightly: they depend on the machine's load (a CI run saw a 54 ms gap once);

// - /wrench carried every row of log.csv (teleop: of feedback.csv), nothing dropped.
// Prints the figures; exits 1 on the first failure.
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import wsProtocol from '@foxglove/ws-protocol';
import { parse as parseMessageDefinition } from '@foxglove/rosmsg';
import { MessageReader } from '@foxglove/rosmsg2-serialization';
import WebSocket from 'ws';

const { FoxgloveClient } = wsProtocol; // a CommonJS module

const [tactus, out, secondsText, command = 'explore'] = process.argv.slice(2);
if (!tactus || !out || !['explore', 'teleop', 'replay'].includes(command)) {
  console.error('usage: node live_view.mjs TACTUS DIR [N] [explore|teleop|replay]');
  process.exit(2);
}
const seconds = Number(secondsText ?? 60);
let failed = false;
function fail(message) {
  console.log(`live_view: FAILED: ${message}`);
  failed = true;
  child?.kill('SIGKILL');
  process.exit(1);
}

const live = ['--live', '127.0.0.1:0', '--live-wait', '20'];
const commands = {
  explore: ['explore', '--realtime', ...live, '--out', out, '--max-time', String(seconds), '--quiet'],
  teleop: ['teleop', '--realtime', ...live, '--out', out],
  replay: ['replay', out, ...live, '--speed', String(seconds)],
};
const child = spawn(tactus, commands[command], { stdio: ['ignore', 'ignore', 'pipe'] });
let stderr = '';
const exited = new Promise((resolve) => child.on('exit', (code) => resolve(code)));
const port = await new Promise((resolve) => {
  child.stderr.on('data', (chunk) => {
    stderr += chunk.toString();
    const m = /live view on ws:\/\/127\.0\.0\.1:(\d+)/.exec(stderr);
    if (m) resolve(Number(m[1]));
  });
  child.on('exit', () => resolve(null));
});
if (!port) fail(`tactus printed no live view port: ${stderr}`);

const expected = ['/tf', '/tf_static', '/wrench', '/joint_states', '/contacts', '/contacts/all',
                  '/model', '/state'];
const rowsFile = command === 'teleop' ? 'feedback.csv' : 'log.csv';
const channels = new Map(); // channel id -> { topic, decode }
const bySubscription = new Map(); // subscription id -> channel id
const counts = new Map();
let startedAt = null;
const wrenchArrivals = [];
const client = new FoxgloveClient({
  ws: new WebSocket(`ws://127.0.0.1:${port}`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]),
});
client.on('error', (e) => fail(`client: ${e?.message ?? e}`));
client.on('advertise', (advertised) => {
  for (const c of advertised) {
    let decode;
    if (c.encoding === 'cdr' && c.schemaEncoding === 'ros2msg') {
      const reader = new MessageReader(parseMessageDefinition(c.schema, { ros2: true }));
      decode = (data) => reader.readMessage(data);
    } else if (c.encoding === 'json' && c.schemaEncoding === 'jsonschema') {
      JSON.parse(c.schema);
      decode = (data) => JSON.parse(new TextDecoder().decode(data));
    } else {
      fail(`${c.topic}: encoding ${c.encoding}, schema ${c.schemaEncoding}`);
    }
    channels.set(c.id, { topic: c.topic, decode });
    bySubscription.set(client.subscribe(c.id), c.id);
  }
});
client.on('status', ({ message }) => {
  if (message === 'run started') startedAt ??= performance.now();
});
client.on('message', ({ subscriptionId, data }) => {
  const now = performance.now();
  const channel = channels.get(bySubscription.get(subscriptionId));
  if (!channel) fail(`a message on an unknown subscription ${subscriptionId}`);
  try {
    channel.decode(data);
  } catch (e) {
    fail(`${channel.topic}: a message does not decode: ${e.message}`);
  }
  counts.set(channel.topic, (counts.get(channel.topic) ?? 0) + 1);
  if (channel.topic === '/wrench') wrenchArrivals.push(now);
});
const closed = new Promise((resolve) => client.on('close', resolve));

const code = await exited;
await Promise.race([closed, new Promise((resolve) => setTimeout(resolve, 3000))]);
if (failed) process.exit(1);
if (code !== 0 && code !== 1) fail(`tactus explore exited with ${code}: ${stderr.slice(-1500)}`);
for (const topic of expected)
  if (![...channels.values()].some((c) => c.topic === topic)) fail(`${topic} was not advertised`);
if (wrenchArrivals.length === 0) fail('no /wrench message arrived');
if (startedAt === null) fail('no "run started" status came');
const first = wrenchArrivals[0] - startedAt;
let gap = 0;
let gapAt = 0;
for (let i = 1; i < wrenchArrivals.length; ++i) {
  const g = wrenchArrivals[i] - wrenchArrivals[i - 1];
  if (g > gap) {
    gap = g;
    gapAt = i;
  }
}
const rows = readFileSync(join(out, rowsFile), 'utf8').trim().split('\n').length - 1;
const summary = expected.map((t) => `${t} ${counts.get(t) ?? 0}`).join(', ');
console.log(`live_view: port ${port}; first /wrench ${first.toFixed(1)} ms after the run's start; ` +
            `longest gap ${gap.toFixed(1)} ms (before /wrench ${gapAt} of ${wrenchArrivals.length}); ` +
            `${rowsFile} ${rows} rows; ${summary}`);
if (first > 2000) fail(`the first /wrench came ${first.toFixed(1)} ms after the run's start (a stall: bound 2 s)`);
if (gap > 1000) fail(`a gap of ${gap.toFixed(1)} ms between two /wrench messages (a stall: bound 1 s)`);
if (wrenchArrivals.length !== rows)
  fail(`/wrench ${wrenchArrivals.length} messages live, ${rowsFile} ${rows} rows`);
console.log('live_view: ok');

// End-to-end tests of `dodgebench report` in a real browser: Debian's chromium, headless,
// driven by playwright-core. A real run (two built-in policies on the easy test suite, with
// recordings) is reported, opened from disk, and checked against its own CSV files.
//
//   DODGEBENCH=build/bin/dodgebench node --test web/tests/
//
// CHROMIUM overrides /usr/bin/chromium. The numbers checked come from the CSV files, parsed
// here independently of the report's own code.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

const dodgebench = process.env.DODGEBENCH;
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';
assert.ok(dodgebench && fs.existsSync(dodgebench), 'set DODGEBENCH to the dodgebench executable');
assert.ok(fs.existsSync(chromiumPath), `${chromiumPath} not found (./setup.sh installs chromium)`);

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'dodgebench-report-test-'));
const runDir = path.join(work, 'run');
const reportDir = path.join(work, 'report');
const brokenDir = path.join(work, 'broken');
let browser, context;

function sh(args) {
  return execFileSync(dodgebench, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

// A results CSV (comment lines, header, quoted cells) -> objects with the raw text of each cell.
function readCsv(file) {
  const lines = fs.readFileSync(file, 'utf8').split('\n').filter((l) => l && !l.startsWith('#'));
  const split = (line) => {
    const out = []; let cell = ''; let q = false;
    for (let i = 0; i < line.length; ++i) {
      const c = line[i];
      if (q) { if (c === '"' && line[i + 1] === '"') { cell += '"'; ++i; } else if (c === '"') q = false; else cell += c; }
      else if (c === '"') q = true; else if (c === ',') { out.push(cell); cell = ''; } else cell += c;
    }
    out.push(cell);
    return out;
  };
  const cols = split(lines[0]);
  return lines.slice(1).map((l) => Object.fromEntries(split(l).map((v, i) => [cols[i], v])));
}

async function openReport(dir) {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  await page.setViewportSize({ width: 1400, height: 1000 });
  await page.goto('file://' + path.join(dir, 'index.html'));
  await page.waitForFunction(() => document.body.dataset.ready === '1');
  return { page, errors };
}

// Pixels of the replay canvas: how many distinct colours, and a fingerprint.
async function canvasPixels(page) {
  return page.evaluate(() => {
    const src = document.getElementById('replay-canvas');
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const colours = new Set();
    let hash = 0;
    for (let i = 0; i < d.length; i += 4) {
      colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
      hash = (hash * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) >>> 0;
    }
    return { colours: colours.size, hash, width: c.width, height: c.height };
  });
}

before(async () => {
  sh(['run', '--policy', 'builtin:straight', '--policy', 'builtin:reactive', '--suite', 'dodgedrone-easy',
    '--record', '--out', runDir, '--quiet']);
  sh(['report', runDir, '--out', reportDir, '--max-recordings', '6']);
  // A damaged copy: the last episode row cut in the middle, one scenario copy gone.
  fs.cpSync(runDir, brokenDir, { recursive: true });
  const episodes = path.join(brokenDir, 'episodes.csv');
  const text = fs.readFileSync(episodes, 'utf8');
  fs.writeFileSync(episodes, text.slice(0, text.length - 40));
  fs.rmSync(path.join(brokenDir, 'scenarios', 'dodgedrone-easy', '0.yaml'));
  sh(['report', brokenDir, '--out', path.join(brokenDir, 'report'), '--max-recordings', '4']);
  browser = await chromium.launch({
    executablePath: chromiumPath, headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--no-first-run'],
  });
  context = await browser.newContext();  // a fresh profile for every run
});

after(async () => {
  if (browser) await browser.close();
  fs.rmSync(work, { recursive: true, force: true });
});

test('the report opens from disk with no console errors and shows the numbers of summary.csv', async () => {
  const { page, errors } = await openReport(reportDir);
  const summary = readCsv(path.join(runDir, 'summary.csv'));
  assert.equal(summary.length, 2);
  for (const r of summary) {
    const row = page.locator(`#leaderboard tr[data-policy="${r.policy}"][data-suite="${r.suite}"]`);
    assert.equal(await row.count(), 1, `a leaderboard row for ${r.policy}`);
    const cell = async (k) => (await row.locator(`td[data-column="${k}"]`).textContent()).trim();
    assert.equal(await cell('episodes'), r.episodes);
    assert.ok(Math.abs(Number(await cell('success_rate')) - 100 * Number(r.success_rate)) <= 0.05 + 1e-9);
    const [lo, hi] = (await cell('ci')).replace(/[[\]]/g, '').split(',').map(Number);
    assert.ok(Math.abs(lo - 100 * Number(r.success_ci95_low)) <= 0.05 + 1e-9, 'interval low');
    assert.ok(Math.abs(hi - 100 * Number(r.success_ci95_high)) <= 0.05 + 1e-9, 'interval high');
    if (r.time_to_finish_median_s !== '')
      assert.ok(Math.abs(Number(await cell('time_to_finish_median_s')) - Number(r.time_to_finish_median_s)) <= 0.0005 + 1e-9);
    assert.equal(await cell('ends_contact'), r.ends_contact);
  }
  // The charts are drawn (one SVG each); a complete folder has one note only: the replay limit.
  assert.ok(await page.locator('.chart svg').count() >= 4);
  assert.deepEqual(await page.locator('#problems li').allTextContents(),
    ['200 recordings; the first 6 are replayed (raise --max-recordings for more)']);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the replay plays: the drone moves between two screenshots, and the frame is not blank', async () => {
  const { page, errors } = await openReport(reportDir);
  await page.waitForFunction(() => window.dodgeReplay);
  await page.waitForTimeout(300);
  const p0 = await page.evaluate(() => window.dodgeReplay.dronePosition(0).toArray());
  const shot0 = await page.locator('#replay-canvas').screenshot();
  const pix0 = await canvasPixels(page);
  await page.click('#replay-play');
  await page.waitForFunction(() => window.dodgeReplay.time > 1.0);
  await page.click('#replay-play');  // pause
  const p1 = await page.evaluate(() => window.dodgeReplay.dronePosition(0).toArray());
  const shot1 = await page.locator('#replay-canvas').screenshot();
  const pix1 = await canvasPixels(page);
  assert.ok(p1[0] - p0[0] > 0.5, `the drone flew forward: x ${p0[0]} -> ${p1[0]}`);
  assert.ok(!shot0.equals(shot1), 'the two screenshots differ');
  assert.notEqual(pix0.hash, pix1.hash);
  assert.ok(pix1.colours > 200, `the frame has ${pix1.colours} colours (a blank one has a few)`);
  assert.deepEqual(errors, []);
  fs.writeFileSync(path.join(work, 'replay.png'), shot1);
  await page.close();
});

test('the contact marker appears at the recorded contact time', async () => {
  const { page, errors } = await openReport(reportDir);
  const episodes = readCsv(path.join(runDir, 'episodes.csv'));
  // The first recorded episode in the list that ended in contact.
  const rows = page.locator('#episodes-table tbody tr');
  let found = false;
  for (let i = 0; i < await rows.count(); ++i) {
    const cells = await rows.nth(i).locator('td').allTextContents();
    if (cells[5] !== 'contact') continue;
    const [policy, suite, scenario, episode] = [cells[1], cells[2], cells[3].split(' ')[0], cells[4]];
    const row = episodes.find((e) => e.policy === policy && e.suite === suite && e.scenario_index === scenario && e.episode === episode);
    const tc = Number(row.contact_time_s);
    await rows.nth(i).click();
    await page.waitForFunction((tc) => window.dodgeReplay && window.dodgeReplay.contactTime === tc, tc);
    const host = page.locator('.replay');
    const at = async (t) => {
      await page.evaluate((t) => window.dodgeReplay.setTime(t), t);
      return host.getAttribute('data-contact-visible');
    };
    assert.equal(await at(tc - 0.01), '0', 'no marker before the contact');
    assert.equal(await at(tc), '1', 'the marker at the contact time');
    assert.equal(await at(tc + 0.05), '1', 'and after it');
    // The top view circles the contact point.
    assert.equal(await page.locator('svg.view-top .contact-marker').count(), 1);
    found = true;
    break;
  }
  assert.ok(found, 'a recorded contact episode in the list');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a damaged folder gives a report that says what is missing', async () => {
  const { page, errors } = await openReport(path.join(brokenDir, 'report'));
  const problems = await page.locator('#problems').textContent();
  assert.match(problems, /episodes\.csv line \d+/, 'the cut row is named');
  assert.match(problems, /summary\.csv counts 100 episodes of builtin:reactive on dodgedrone-easy but episodes\.csv holds 99/);
  assert.ok(await page.locator('#leaderboard tbody tr').count() === 2, 'the leaderboard is still shown');
  assert.deepEqual(errors, []);
  // A replay file lost after the report was written: the page says so when it is picked.
  fs.rmSync(path.join(brokenDir, 'report', 'data', 'episode-1.js'));
  await page.click('#episodes-table tbody tr[data-index="1"]');
  await page.waitForSelector('#episode-error');
  assert.match(await page.locator('#episode-error').textContent(), /Recording 1 cannot be shown: cannot load data\/episode-1\.js/);
  await page.close();
});

test('--png writes the key charts and top views as PNG files', () => {
  const out = path.join(work, 'png-report');
  const log = sh(['report', runDir, '--out', out, '--max-recordings', '2', '--png', '--png-episodes', '2']);
  for (const name of ['success', 'times', 'speeds', 'clearance', 'top-0', 'top-1']) {
    const file = path.join(out, 'png', `${name}.png`);
    assert.ok(log.includes(file), `the command names ${file}`);
    const bytes = fs.readFileSync(file);
    assert.ok(bytes.subarray(0, 8).equals(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a])), `${name}: a PNG`);
    const width = bytes.readUInt32BE(16), height = bytes.readUInt32BE(20);
    assert.ok(width >= 600 && height >= 150, `${name}: ${width} x ${height}`);
    // A blank or near-blank picture of this size compresses to a few kB.
    assert.ok(bytes.length > 15000, `${name}: ${bytes.length} bytes`);
  }
});

// The report page: reads window.DODGE_RESULTS (data/results.js, written by `dodgebench report`)
// and builds the leaderboard, the charts, the list of recorded episodes and, for the chosen
// one, its views and the 3D replay. Episode data is loaded on demand with <script> tags, which
// work from file:// where fetch() does not.
import { successChart, distributionChart, clearanceHistogram, endsChart, timeSeries } from './charts.js';
import { topView, sideView } from './views.js';
import { Replay } from './replay.js';
import { rowsOf, formatNumber, el } from './util.js';

const data = window.DODGE_RESULTS;
const app = document.getElementById('app');

function loadScript(src) {
  return new Promise((resolve, reject) => {
    const s = document.createElement('script');
    s.src = src;
    s.onload = () => resolve();
    s.onerror = () => reject(new Error(`cannot load ${src}`));
    document.head.appendChild(s);
  });
}

const episodeCache = new Map();
async function loadEpisode(index) {
  if (!episodeCache.has(index)) {
    const rec = data.recordings[index];
    const pending = loadScript(rec.file).then(() => {
      const ep = window.DODGE_EPISODES[index];
      const env = ep.scene && ep.scene.environment;
      if (env && env.glb && !(window.DODGE_ENV && window.DODGE_ENV[env.glb])) return loadScript(env.glb).then(() => ep);
      return ep;
    });
    pending.catch(() => episodeCache.delete(index));  // try again on the next click
    episodeCache.set(index, pending);
  }
  return episodeCache.get(index);
}

function header() {
  app.append(el('h1', {}, 'dodgebench report'));
  app.append(el('div', { class: 'meta' }, `${data.results_dir} · made by ${data.generated_by}`));
  const details = el('details', {}, el('summary', { class: 'meta' }, 'run provenance (results header)'));
  details.append(el('pre', { class: 'meta' }, data.header.join('\n')));
  app.append(details);
  const problems = el('div', { id: 'problems' });
  if (data.problems.length) {
    problems.append(el('b', {}, 'What this folder is missing or gets wrong (the rest is reported as it is):'));
    const ul = el('ul');
    for (const p of data.problems) ul.append(el('li', {}, p));
    problems.append(ul);
  }
  app.append(problems);
}

const boardColumns = [
  ['policy', 'policy', 'text'], ['suite', 'suite', 'text'], ['group', 'level / environment', 'text'],
  ['episodes', 'episodes'], ['success_rate', 'success %'], ['ci', '95 % interval'],
  ['time_to_finish_median_s', 'time to finish median (s)'], ['time_to_finish_mean_s', 'mean (s)'],
  ['avg_speed_mean_mps', 'avg speed (m/s)'], ['max_speed_mean_mps', 'max speed (m/s)'],
  ['min_clearance_median_m', 'min clearance median (m)'],
  ['ends_goal', 'goal'], ['ends_contact', 'contact'], ['ends_out_of_bounds', 'out of bounds'],
  ['ends_timeout', 'timeout'], ['ends_policy_error', 'policy error'], ['ends_diverged', 'diverged'],
];

function leaderboard(board) {
  app.append(el('h2', {}, 'Leaderboard'));
  if (data.summary_recomputed) app.append(el('p', { class: 'note' }, 'Recomputed from episodes.csv: summary.csv is missing.'));
  const have = new Set(data.summary.columns);
  const cols = boardColumns.filter(([k]) => k === 'group' || k === 'ci' ? true : have.has(k));
  const table = el('table', { id: 'leaderboard' });
  const tr = el('tr');
  for (const [, label, kind] of cols) tr.append(el('th', { class: kind || '' }, label));
  table.append(el('thead', {}, tr));
  const body = el('tbody');
  for (const r of board) {
    const row = el('tr', { 'data-policy': r.policy, 'data-suite': r.suite });
    for (const [k, , kind] of cols) {
      let text, value = r[k];
      if (k === 'group') text = `${r.level ?? '-'} / ${r.environment ?? '-'}`;
      else if (k === 'success_rate') text = value == null ? '—' : formatNumber(100 * value, 1);
      else if (k === 'ci') text = r.success_ci95_low == null ? '—' : `[${formatNumber(100 * r.success_ci95_low, 1)}, ${formatNumber(100 * r.success_ci95_high, 1)}]`;
      else if (kind === 'text') text = value ?? '';
      else text = value == null ? '—' : Number.isInteger(value) ? String(value) : formatNumber(value, 3);
      const td = el('td', { class: kind || '', 'data-column': k }, text);
      if (typeof value === 'number') td.dataset.value = String(value);
      row.append(td);
    }
    body.append(row);
  }
  table.append(body);
  app.append(el('div', { class: 'scroll' }, table));
}

function charts(board, episodes) {
  app.append(el('h2', {}, 'Charts'));
  const box = el('div', { class: 'charts' });
  const add = (title, node) => { if (node) box.append(el('div', { class: 'chart' }, el('h3', {}, title), node)); };
  add('Success rate with its 95 % (Wilson) interval', successChart(board));
  add('Time to finish, successful episodes (s)', distributionChart(episodes.filter((e) => e.success === 1), 'time_to_finish_s', 'time to finish (s)'));
  add('Average speed, all episodes (m/s)', distributionChart(episodes, 'avg_speed_mps', 'average speed (m/s)'));
  add('Minimum clearance over each episode (m; below 0 is contact)', clearanceHistogram(episodes));
  add('How episodes end', endsChart(episodes));
  app.append(box);
}

const palette = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2'];

function recordedEpisodes(episodes) {
  app.append(el('h2', {}, 'Recorded episodes'));
  if (!data.recordings.length) {
    app.append(el('p', { class: 'note', id: 'no-recordings' }, 'No recordings in this folder: run `dodgebench run --record` to replay episodes.'));
    return;
  }
  const table = el('table', { id: 'episodes-table' });
  const head = el('tr');
  for (const h of ['#', 'policy', 'suite', 'scenario', 'episode', 'end', 'time to finish (s)', 'avg speed (m/s)', 'min clearance (m)', 'contact (s)'])
    head.append(el('th', { class: ['policy', 'suite', 'scenario', 'end'].includes(h) ? 'text' : '' }, h));
  table.append(el('thead', {}, head));
  const body = el('tbody');
  const rows = [];
  for (const rec of data.recordings) {
    const e = episodes[rec.row];
    const tr = el('tr', { 'data-index': rec.index },
      el('td', {}, String(rec.index)), el('td', { class: 'text' }, e.policy), el('td', { class: 'text' }, e.suite),
      el('td', { class: 'text' }, `${e.scenario_index} ${e.scenario}`), el('td', {}, String(e.episode)),
      el('td', { class: 'text' }, e.end_reason), el('td', {}, formatNumber(e.time_to_finish_s, 3)),
      el('td', {}, formatNumber(e.avg_speed_mps, 3)), el('td', {}, formatNumber(e.min_clearance_m, 3)),
      el('td', {}, formatNumber(e.contact_time_s, 3)));
    tr.addEventListener('click', () => select(rec.index));
    body.append(tr);
    rows.push(tr);
  }
  table.append(body);
  app.append(el('div', { class: 'scroll' }, table));

  const panel = el('div', { id: 'episode' });
  app.append(panel);
  let replay = null;

  async function select(index) {
    try {
      await show(index);
    } catch (e) {
      // A replay file deleted or cut after the report was written: say so in the page.
      panel.replaceChildren(el('p', { class: 'note', id: 'episode-error' }, `Recording ${index} cannot be shown: ${e.message}`));
    }
  }

  async function show(index) {
    rows.forEach((r) => r.classList.toggle('selected', Number(r.dataset.index) === index));
    const rec = data.recordings[index];
    const row = episodes[rec.row];
    const ep = await loadEpisode(index);
    panel.replaceChildren();
    panel.append(el('h3', {}, `${row.policy} · ${row.suite} · scenario ${row.scenario_index} (${row.scenario}) · episode ${row.episode}: ${row.end_reason}`
      + (ep.contact ? ` at ${formatNumber(ep.contact.t, 3)} s on ${ep.contact.object}` : '')));
    if (!ep.scene) panel.append(el('p', { class: 'note' }, 'The scenario of this recording is not available: the obstacles are not shown.'));
    const views = el('div', { class: 'views' });
    views.append(el('div', {}, el('h3', {}, 'Top view (path coloured by speed; obstacles where they were as the drone passed)'), topView(ep)));
    views.append(el('div', {}, el('h3', {}, 'Side view'), sideView(ep)));
    views.append(el('div', {}, el('h3', {}, 'Speed and clearance over time'), timeSeries(ep)));
    panel.append(views);

    // The replay: this episode and, to compare, every other recording on the same scenario.
    panel.append(el('h3', {}, '3D replay'));
    const same = data.recordings.filter((r) => {
      const o = episodes[r.row];
      return o.suite === row.suite && o.scenario_index === row.scenario_index;
    });
    const tracks = el('div', { class: 'tracks' });
    const chosen = new Set([index]);
    same.forEach((r, i) => {
      const o = episodes[r.row];
      const box = el('input', { type: 'checkbox', 'data-index': r.index });
      box.checked = r.index === index;
      box.addEventListener('change', async () => {
        if (box.checked) chosen.add(r.index); else chosen.delete(r.index);
        if (!chosen.size) { chosen.add(index); box.checked = r.index === index; }
        await fly();
      });
      tracks.append(el('label', {}, box, el('span', { class: 'swatch', style: `background:${palette[i % palette.length]}` }),
        `${o.policy} ep ${o.episode} (${o.end_reason})`));
    });
    if (same.length > 1) panel.append(el('div', { class: 'note' }, 'Other recordings of this scenario, flown in the same replay:'), tracks);
    const host = el('div', { class: 'replay' });
    panel.append(host);
    async function fly() {
      const list = [];
      for (const r of same) if (chosen.has(r.index)) list.push({ ep: await loadEpisode(r.index), color: palette[same.indexOf(r) % palette.length], label: episodes[r.row].policy });
      if (replay) replay.dispose();
      replay = new Replay(host, list);
      window.dodgeReplay = replay;
    }
    await fly();
  }
  select(data.recordings[0].index);
}

function main() {
  if (!data) {
    app.append(el('p', {}, 'data/results.js is missing: run `dodgebench report RESULTS_DIR --out THIS_FOLDER` again.'));
    return;
  }
  const board = rowsOf(data.summary);
  const episodes = rowsOf(data.episodes);
  header();
  leaderboard(board);
  charts(board, episodes);
  const overview = el('section', { id: 'overview' });
  overview.append(...app.childNodes);
  app.append(overview);
  recordedEpisodes(episodes);
  document.body.dataset.ready = '1';
}

try {
  main();
} catch (e) {
  app.append(el('pre', { id: 'fatal' }, `The report failed to draw: ${e.stack || e}`));
  throw e;
}

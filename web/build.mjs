// Builds the report's browser code into one offline script plus its page:
//   node build.mjs --out DIR   ->  DIR/dodgebench-report.js, DIR/index.html
// Every library (three.js, Observable Plot, d3) is bundled in; the page needs no network.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
let esbuild;
try {
  esbuild = await import('esbuild');
} catch {
  console.error('web/node_modules is missing or incomplete: run ./setup.sh --deps-only (npm ci in web/)');
  process.exit(1);
}
const i = process.argv.indexOf('--out');
if (i < 0 || !process.argv[i + 1]) {
  console.error('usage: node build.mjs --out DIR');
  process.exit(2);
}
const out = path.resolve(process.argv[i + 1]);
fs.mkdirSync(out, { recursive: true });
await esbuild.build({
  entryPoints: [path.join(here, 'src/main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  legalComments: 'eof',  // keeps the libraries' licence notices in the bundle
  outfile: path.join(out, 'dodgebench-report.js'),
  logLevel: 'warning',
});
fs.copyFileSync(path.join(here, 'src/index.html'), path.join(out, 'index.html'));

// Small DOM and table helpers shared by the report's modules.

// {columns, rows} (as results.js holds a CSV) -> one object per row.
export function rowsOf(table) {
  return table.rows.map((r) => Object.fromEntries(table.columns.map((c, i) => [c, r[i]])));
}

// Fixed decimals, "—" for a missing value (an empty CSV cell).
export function formatNumber(x, decimals) {
  if (x == null || Number.isNaN(x)) return '—';
  return Number(x).toFixed(decimals);
}

export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  for (const c of children) node.append(c);
  return node;
}

// Speed colour ramp (viridis-like), t in [0, 1].
const ramp = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
export function speedColor(t) {
  const x = Math.min(1, Math.max(0, t)) * (ramp.length - 1);
  const i = Math.min(ramp.length - 2, Math.floor(x));
  const f = x - i;
  return ramp[i].map((c, k) => Math.round(c + f * (ramp[i + 1][k] - c)));
}

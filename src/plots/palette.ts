// Distinct colours for plot series, readable on the dark panel.
export const SERIES_COLORS = [
  '#f59e0b',
  '#60a5fa',
  '#34d399',
  '#f472b6',
  '#a78bfa',
  '#f87171',
  '#22d3ee',
  '#facc15',
  '#fb923c',
  '#4ade80',
  '#c084fc',
  '#94a3b8',
];
export const seriesColor = (i: number) => SERIES_COLORS[i % SERIES_COLORS.length];

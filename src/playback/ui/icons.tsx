// Small transport icons drawn as SVG (not font glyphs, which some systems lack).
const box = { width: 14, height: 14, viewBox: '0 0 14 14', 'aria-hidden': true, fill: 'currentColor' } as const;
export const PlayIcon = () => (
  <svg {...box}>
    <path d="M3 1.5v11l9-5.5z" />
  </svg>
);
export const PauseIcon = () => (
  <svg {...box}>
    <rect x="2.5" y="1.5" width="3.2" height="11" rx="0.6" />
    <rect x="8.3" y="1.5" width="3.2" height="11" rx="0.6" />
  </svg>
);
export const StopIcon = () => (
  <svg {...box}>
    <rect x="2" y="2" width="10" height="10" rx="1" />
  </svg>
);
export const StepIcon = () => (
  <svg {...box}>
    <path d="M2 1.5v11l7-5.5z" />
    <rect x="10" y="1.5" width="2.4" height="11" rx="0.5" />
  </svg>
);

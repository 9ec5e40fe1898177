import { describe, expect, it } from 'vitest';
import { decimalsFor, formatNumber, fullNumber } from './NumberField';

describe('number display', () => {
  it('shows two decimals finer than the step, 2 to 4, without trailing zeros', () => {
    expect(decimalsFor(0.01)).toBe(4); // metres: to 0.1 mm
    expect(decimalsFor(0.05)).toBe(4);
    expect(decimalsFor(1)).toBe(2); // degrees, weights
    expect(decimalsFor(0.001)).toBe(4);
    expect(formatNumber(0.30692812345)).toBe('0.3069');
    expect(formatNumber(57.29577951308232, decimalsFor(1))).toBe('57.3');
    expect(formatNumber(0.02)).toBe('0.02');
    expect(formatNumber(-0.00001)).toBe('0');
  });

  it('keeps the whole value for the title', () => {
    expect(fullNumber(0.30692812345, 'm')).toBe('0.30692812345 m');
    expect(fullNumber(2)).toBe('2');
  });
});

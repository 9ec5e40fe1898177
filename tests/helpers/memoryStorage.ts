import type { KeyValueStorage } from '../../src/store/autosaveStorage';

/** A real key-value store with localStorage's contract (Node has no localStorage); counts writes, per key too. */
export class MemoryStorage implements KeyValueStorage {
  private map = new Map<string, string>();
  writes = 0;
  readonly writesOf = new Map<string, number>();
  get length() {
    return this.map.size;
  }
  key(index: number) {
    return [...this.map.keys()][index] ?? null;
  }
  keys() {
    return [...this.map.keys()];
  }
  getItem(key: string) {
    return this.map.get(key) ?? null;
  }
  setItem(key: string, value: string) {
    this.writes++;
    this.writesOf.set(key, (this.writesOf.get(key) ?? 0) + 1);
    this.map.set(key, String(value));
  }
  removeItem(key: string) {
    this.map.delete(key);
  }
}

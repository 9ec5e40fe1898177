import type { KeyValueStorage } from '../../src/store/programLibrary';

/** A real key-value store with localStorage's contract (Node has no localStorage). */
export class MemoryStorage implements KeyValueStorage {
  private map = new Map<string, string>();
  writes = 0;
  getItem(key: string) {
    return this.map.get(key) ?? null;
  }
  setItem(key: string, value: string) {
    this.writes++;
    this.map.set(key, String(value));
  }
  removeItem(key: string) {
    this.map.delete(key);
  }
}

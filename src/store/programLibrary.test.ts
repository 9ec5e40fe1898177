import { describe, expect, it } from 'vitest';
import { newProgram } from '../program/newProgram';
import { deleteFromLibrary, listLibrary, saveToLibrary } from './programLibrary';
import { MemoryStorage } from '../../tests/helpers/memoryStorage';

describe('program library', () => {
  it('saves, lists newest first, reports broken entries, and deletes', () => {
    const storage = new MemoryStorage();
    saveToLibrary(storage, 'A', newProgram(undefined, 'A'), new Date('2024-01-01'));
    saveToLibrary(storage, 'B', newProgram(undefined, 'B'), new Date('2024-02-01'));
    const raw = JSON.parse(storage.getItem('brio.library')!);
    raw.C = { savedAt: 'x', program: { nope: true } };
    storage.setItem('brio.library', JSON.stringify(raw));
    const list = listLibrary(storage);
    expect(list.entries.map((e) => e.name)).toEqual(['B', 'A']);
    expect(list.unreadable.map((u) => u.name)).toEqual(['C']);
    deleteFromLibrary(storage, 'B');
    expect(listLibrary(storage).entries.map((e) => e.name)).toEqual(['A']);
  });
});

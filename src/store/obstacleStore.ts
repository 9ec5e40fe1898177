// Which obstacles intersect the robot at its start pose (see `useObstacleCheck`), for Problems.
import { create } from 'zustand';
import type { ObstacleHit } from '../program/obstacles';

export const useObstacleStore = create<{ hits: ObstacleHit[] }>()(() => ({ hits: [] }));

// The link's settings, saved per browser (localStorage), never in the program file.
import { DEFAULT_LINK_URL, DEFAULT_TOPICS, type LinkTopics } from './types';

export type LinkSettings = {
  url: string;
  topics: LinkTopics;
  /** Commands per second, or null for every solved frame (60 Hz). */
  rateHz: number | null;
};

export const LINK_SETTINGS_KEY = 'brio.robotLink.v1';
export const DEFAULT_LINK_SETTINGS: LinkSettings = { url: DEFAULT_LINK_URL, topics: DEFAULT_TOPICS, rateHz: null };
/** The rates offered besides every frame. */
export const LINK_RATES = [30, 20, 10] as const;

const text = (v: unknown, fallback: string) => (typeof v === 'string' && v.trim() ? v.trim() : fallback);

/** The saved settings, each field checked; anything unreadable falls back to its default. */
export function loadLinkSettings(storage: Pick<Storage, 'getItem'>): LinkSettings {
  let raw: Record<string, unknown> = {};
  try {
    const parsed: unknown = JSON.parse(storage.getItem(LINK_SETTINGS_KEY) ?? '{}');
    if (parsed && typeof parsed === 'object') raw = parsed as Record<string, unknown>;
  } catch {
    // unreadable: defaults
  }
  const topics = (raw.topics && typeof raw.topics === 'object' ? raw.topics : {}) as Record<string, unknown>;
  const rate = raw.rateHz;
  return {
    url: text(raw.url, DEFAULT_LINK_URL),
    topics: {
      command: text(topics.command, DEFAULT_TOPICS.command),
      feedback: text(topics.feedback, DEFAULT_TOPICS.feedback),
      events: text(topics.events, DEFAULT_TOPICS.events),
    },
    rateHz: typeof rate === 'number' && (LINK_RATES as readonly number[]).includes(rate) ? rate : null,
  };
}

export function saveLinkSettings(storage: Pick<Storage, 'setItem'>, settings: LinkSettings) {
  try {
    storage.setItem(LINK_SETTINGS_KEY, JSON.stringify(settings));
  } catch {
    // storage full or blocked: the settings still apply to this session
  }
}

/** Why a topic name cannot be used, or null (ROS names: start with "/", no spaces). */
export function topicProblem(topic: string): string | null {
  if (!topic.startsWith('/')) return `"${topic.slice(0, 60)}" must start with "/"`;
  if (/\s/.test(topic)) return `"${topic.slice(0, 60)}" must have no spaces`;
  return null;
}

// The core's messages by key (internal/message.ts, on the floor so that core/internal/ may name them too).
export * from './internal/message';

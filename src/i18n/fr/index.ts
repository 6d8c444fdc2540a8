import type { Messages } from '../catalog';

// Every file beside this one is a feature's messages (a default-exported object): this chunk holds them all.
const parts = import.meta.glob<Messages>(['./*.ts', '!./index.ts'], { eager: true, import: 'default' });

export default Object.assign({}, ...Object.values(parts)) as Messages;

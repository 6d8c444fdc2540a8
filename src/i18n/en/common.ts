/** Strings that belong to no one feature. Each feature keeps its own file beside this one. */
export default {
  'app.name': 'Ripplet',
} as const;

/** Strings that belong to no one feature. Each feature keeps its own file beside this one. */
export default {
  'app.name': 'Ripplet',
  'app.title': 'Ripplet — shape-preserving subdivision curves',
  'offline.newVersion': 'A new version is ready. This tab still runs the version it opened with; reload to use the new one.',
  'notice.reload': 'Reload',
} as const;

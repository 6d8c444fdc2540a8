/** The notices strings. */
export default {
  'notices.dismiss': 'Dismiss',
  'notices.linkNotOpened': 'The link was not opened: {error}. The design stays as it was.',
  'notices.viewNotApplied': 'The link\'s view was not applied: {error}',
  'notices.workerFallback': 'Web workers could not be started here ({reason}). Ripplet computes on this page instead, within the same limits; large scenes may respond more slowly.',
  'notices.newBuild': 'A new version of Ripplet is installed. This tab keeps working as it is; reload the page to use the new version.',
} as const;

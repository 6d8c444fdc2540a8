/** The notices strings. */
export default {
  'notices.dismiss': 'Dismiss',
  'notices.linkNotOpened': 'The link was not opened: {error}. The design stays as it was.',
  'notices.viewNotApplied': 'The link\'s view was not applied: {error}',
  'notices.workerFallback': 'Web workers could not be started here ({reason}). Ripplet computes on this page instead, within the same limits; large scenes may respond more slowly.',
  'notices.otherTab': 'Another tab saved a different design at {time}. Both are kept: each tab autosaves its own, and Ripplet opened without a link offers the other.',
  'notices.unsavedTab': 'Unsaved tab, {time}',
  'notices.notKept': 'A closed tab\'s design could not be kept in Saved designs ({error}); it stays in this browser\'s storage and is offered again next time.',
  'notices.keptTabs': { one: 'Kept a closed tab\'s unsaved design in Saved designs: {names}.', other: 'Kept {count} closed tabs\' unsaved designs in Saved designs: {names}.' },
  'notices.closedTabsSaved': '{text} The closed tabs\' designs are in Saved designs.',
  'notices.reopenOffer': 'The offer to reopen closed tabs',
  'notices.opened': 'Opened \'{name}\' (Undo goes back)',
} as const;

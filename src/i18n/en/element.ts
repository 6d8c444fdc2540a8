/** <ripplet-editor> (ui/element/) and the element snippet of the Embed button (ui/modes/). */
export default {
  'element.region.editor': 'Editor',
  'element.region.controls': 'Controls',
  'element.notAppliedAttributes': 'The attributes were not applied: {reason}.',
  'embed.elementButton': 'Element',
  'embed.elementButtonTitle': 'Copy a <ripplet-editor> element with this design, for a page that loads element.js (no iframe)',
  'embed.elementField': 'Element code',
  'embed.elementCopied': 'Element code copied: paste the <script> and <ripplet-editor> into a web page or a course page',
  'embed.elementSelected': 'The element code is selected in the field beside the toolbar: press Ctrl+C (⌘C) to copy it',
} as const;

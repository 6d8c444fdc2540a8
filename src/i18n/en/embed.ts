/** The embed's message API and <ripplet-editor>'s design (state/embed/, ui/embed/): a host developer reads these. */
export default {
  'embedApi.pointsShape': 'points must be [[x, y], …] or "x,y;x,y;…"',
  'embedApi.pointNumbers': 'points: point {index} must be [x, y] with finite numbers',
  'embedApi.designObject': 'the design must be an object such as { "h": 0.25 }',
  'embedApi.unknownKey': 'unknown key {key} (expected {keys})',
  'embedApi.figureId': 'figure must be a figure id such as pitolli-4, or null',
  'embedApi.notAParameter': '{key} is not a parameter of scheme {family} (its parameters: {keys})',
  'embedApi.number': '{key} must be a number, got {value}',
  'embedApi.closed': 'closed must be true or false, got {value}',
  'embedApi.textOrNumber': '{key} must be text or a number',
  'embedApi.originEncoding': 'origin: malformed percent-encoding in {text}',
  'embedApi.originEmpty': 'origin is empty (expected an origin such as https://course.example)',
  'embedApi.originCount': 'origin names {count} origins; at most {max}',
  'embedApi.originShape': 'origin must be origins such as https://course.example (scheme, host and port, no path), got {text}',
  'embedApi.version': 'version {version} is not spoken here (this embed speaks version {spoken})',
  'embedApi.unknownType': 'unknown message type {type} (expected ripplet:get or ripplet:set)',
  'embedApi.foreignOrigin': "messages from {origin} are not accepted: this embed's link allows only {allowed}",
} as const;

/** A number as the reasons shown to readers write it: a true minus sign (U+2212), as in the papers, not a hyphen. */
export function numberText(value: number): string {
  return value < 0 ? `−${String(-value)}` : String(value);
}

/** A number as the papers print it: the shortest exact digits, with a true minus sign. */
export const signedText = (value: number): string => (value < 0 ? `−${String(-value)}` : String(value));

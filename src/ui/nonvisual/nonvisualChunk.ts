// The chunk of the non-visual views: the audio trace, the descriptions, the data tables and the live description.
export { createNonVisual } from './nonvisual';
export { browserAudio, createListener } from './listen';

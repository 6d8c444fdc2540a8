import { addEnglish } from './catalog';
import properties from './en/properties';
import teach from './en/teach';
import verdict from './en/verdict';
import files from './en/files';
import points from './en/points';
import shortcuts from './en/shortcuts';

/**
 * The English of the views in the lazy chunks (the Details panels, side by side, the file tools, the help dialog):
 * each chunk imports this module, so that these words arrive with the code that shows them.
 */
const late = {
  ...properties,
  ...teach,
  ...verdict,
  ...files,
  ...points,
  ...shortcuts,
};

addEnglish(late as never);

export default late;

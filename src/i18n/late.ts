import { addEnglish } from './catalog';
import properties from './en/properties';
import teach from './en/teach';
import verdict from './en/verdict';

/**
 * The English of the views in the lazy chunks (the Details panels, side by side, the file tools, the help dialog):
 * each chunk imports this module, so that these words arrive with the code that shows them.
 */
const late = {
  ...properties,
  ...teach,
  ...verdict,
};

addEnglish(late as never);

export default late;

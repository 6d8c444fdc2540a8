import * as v from 'valibot';
import { MAX_COORDINATE, MAX_CUSTOM_LENGTH, MAX_LEVEL, MAX_POINTS } from '../core/budgets';
import { FAMILY_IDS, familyOf, type FamilyId } from '../schemes/index';
import type { Level, Scheme } from './types';
import { t } from '../i18n/catalog';

// Valibot schemas for the parts of a design, shared by validateDesign, autosaves and the JSON file format.

const families = (): string => `${FAMILY_IDS.slice(0, -1).join(', ')} ${t('link.or')} ${FAMILY_IDS[FAMILY_IDS.length - 1]}`;

const param = (name: string) => v.number(() => t('valid.isNumber', { name }));

/** Messages for an object's own issues: not an object, a key missing, or a key it does not allow. */
const objectMessage = (what: () => string, keys: string) => (issue: v.BaseIssue<unknown>): string => {
  const key = issue.path?.[issue.path.length - 1]?.key;
  if (issue.expected === 'never') return t('valid.unknownKeyIn', { key: String(issue.input), what: what(), keys });
  if (key !== undefined && issue.input === undefined) return t('valid.keyMissing', { key: String(key) });
  return t('valid.mustBeObject', { what: what() });
};

const coordinate = (axis: 'x' | 'y') =>
  v.pipe(
    v.number(() => t('valid.isNumber', { name: axis })),
    v.finite(() => t('valid.isFinite', { name: axis })),
    v.check((value) => Math.abs(value) <= MAX_COORDINATE, (issue) => t('valid.coordinateLarge', { axis, value: String(issue.input) })),
  );

/** A control point [x, y]: two finite numbers, each at most 1e6 in size. */
export const pointSchema = v.pipe(
  v.custom<unknown[]>(Array.isArray, () => t('valid.pointPair')),
  v.length(2, (issue) => t('valid.pointLength', { count: issue.received })),
  v.strictTuple([coordinate('x'), coordinate('y')]),
);

/**
 * At most MAX_POINTS control points; the count is checked before any point is looked at. The fewest points a
 * design needs depend on its scheme and closure: validateDesign checks them (pointCountError).
 */
export const pointsSchema = (name: string) =>
  v.pipe(
    v.custom<unknown[]>(Array.isArray, () => t('valid.pointsList', { name })),
    v.maxLength(MAX_POINTS, (issue) => t('valid.pointsCount', { name, count: issue.received, max: String(MAX_POINTS) })),
    v.array(pointSchema),
  );

/** A custom mask's coefficients: a list of at most MAX_CUSTOM_LENGTH numbers (the sum rule is schemeError's). */
const customCoefficientsSchema = v.pipe(
  v.custom<unknown[]>(Array.isArray, () => t('valid.coefficients')),
  v.maxLength(MAX_CUSTOM_LENGTH, (issue) => t('valid.coefficientsCount', { count: issue.received, max: String(MAX_CUSTOM_LENGTH) })),
  v.array(v.pipe(v.number(() => t('valid.coefficient')), v.finite(() => t('valid.coefficientFinite')))),
);

/** One family's scheme object: its id and exactly its fields, numbers or lists of numbers. */
function familySchema(id: FamilyId) {
  const fields = familyOf({ family: id }).fields;
  const entries: Record<string, v.GenericSchema> = { family: v.literal(id) };
  for (const field of fields) {
    const value = field.kind === 'numbers' ? customCoefficientsSchema : param(field.name);
    entries[field.name] = field.optional ? v.optional(value) : value;
  }
  return v.strictObject(entries, objectMessage(() => t('valid.aScheme', { family: id }), fields.map((field) => field.name).join(', ')));
}

/** The scheme's family and parameters; their ranges are checked afterwards by schemeError. */
export const schemeSchema = v.pipe(
  v.looseObject({ family: v.picklist(FAMILY_IDS, (issue) => t('valid.unknownFamily', { family: String(issue.input), families: families() })) }, objectMessage(() => t('valid.scheme'), t('valid.schemeKeys'))),
  v.variant('family', FAMILY_IDS.map(familySchema) as unknown as v.VariantOptions<'family'>) as unknown as v.GenericSchema<{ family: FamilyId }>,
) as unknown as v.GenericSchema<unknown, Scheme>;

/** 'auto' or a whole level 0 … MAX_LEVEL. */
export const levelSchema = v.custom<Level>(
  (value) => value === 'auto' || (typeof value === 'number' && Number.isInteger(value) && value >= 0 && value <= MAX_LEVEL),
  () => t('valid.level', { max: String(MAX_LEVEL) }),
);

/** Whether an open curve is interpolated at its ends. */
export const endsSchema = v.picklist(['free', 'interpolate'], () => t('valid.ends'));

/** A design as stored in autosaves: these five keys, and compare (the second scheme of side by side) when it is on. */
export const designSchema = v.strictObject(
  {
    scheme: schemeSchema,
    points: pointsSchema('points'),
    closed: v.boolean(() => t('valid.closed')),
    ends: endsSchema,
    level: levelSchema,
    compare: v.optional(schemeSchema),
  },
  objectMessage(() => t('valid.aDesign'), 'scheme, points, closed, ends, level, compare'),
);

export { issueText } from './messages';

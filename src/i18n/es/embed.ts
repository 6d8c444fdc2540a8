import type { Messages } from '../catalog';

export default {
  'embedApi.pointsShape': 'points debe ser [[x, y], …] o "x,y;x,y;…"',
  'embedApi.pointNumbers': 'points: el punto {index} debe ser [x, y] con números finitos',
  'embedApi.designObject': 'el diseño debe ser un objeto como { "h": 0.25 }',
  'embedApi.unknownKey': 'clave desconocida {key} (se esperaba {keys})',
  'embedApi.figureId': 'figure debe ser un id de figura como pitolli-4, o null',
  'embedApi.notAParameter': '{key} no es un parámetro del esquema {family} (sus parámetros: {keys})',
  'embedApi.number': '{key} debe ser un número; se recibió {value}',
  'embedApi.closed': 'closed debe ser true o false; se recibió {value}',
  'embedApi.textOrNumber': '{key} debe ser un texto o un número',
  'embedApi.originEncoding': 'origin: codificación por porcentaje mal formada en {text}',
  'embedApi.originEmpty': 'origin está vacío (se esperaba un origen como https://course.example)',
  'embedApi.originCount': 'origin nombra {count} orígenes; como mucho {max}',
  'embedApi.originShape': 'origin deben ser orígenes como https://course.example (esquema, host y puerto, sin ruta); se recibió {text}',
  'embedApi.version': 'aquí no se entiende la versión {version} (esta inserción entiende la versión {spoken})',
  'embedApi.unknownType': 'tipo de mensaje desconocido {type} (se esperaba ripplet:get o ripplet:set)',
  'embedApi.foreignOrigin': 'no se aceptan mensajes de {origin}: el enlace de esta inserción solo permite {allowed}',
} satisfies Messages;

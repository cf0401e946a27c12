// kinds.js: how a parameter reaches its uniform, by the manifest feed's `how`:
// "" as it is, or the matV transform ("point", "direction", "vector").
// Generated from PARAM_KINDS in shadergen/params.py by its write_generated():
// do not edit; tests/test_param_kinds.py checks that it is current.

export const PARAM_TRANSFORMS = Object.freeze({
  "value": "",
  "point": "point",
  "direction": "direction",
  "vector": "vector",
  "colour": "",
});

// Prettier, checked by `npm run lint` and `npm test`, applied by `npm run format`. The width and
// quotes the code was written in (of 120, 140, 160 and 180 columns, 160 changed the fewest lines
// for its width); everything else is Prettier's default.
export default { printWidth: 160, singleQuote: true };

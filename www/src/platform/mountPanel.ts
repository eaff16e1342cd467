// The one place the platform layer gets the panel from (element, embed page, standalone file).
// TEMPORARY: the first-page bridge; becomes `export { mountPanel } from '../panel';` when the
// panel branch lands.
export { mountPanel } from './firstPageAdapter';

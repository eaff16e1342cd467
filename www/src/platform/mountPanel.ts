// The one place the platform layer gets the panel from (element, embed page, standalone file).
export { mountPanel } from '../panel';

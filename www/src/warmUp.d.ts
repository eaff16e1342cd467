// The first script's warm-up requests, made at build time (www/vite.config.ts, `warmUpRequests`,
// from src/instrument/warmUp.ts).
declare module 'virtual:servodyn-warm-up' {
  import type { FrameRequest } from './core';
  /** The default design's first frame request, then its deferred figures' request. */
  const requests: FrameRequest[];
  export default requests;
}

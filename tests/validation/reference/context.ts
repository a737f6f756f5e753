/** A model context for driving one model directly under the `corrected` profile. */
import { SimLog } from '../../../worker/kernel/log.js';
import type { ModelContext } from '../../../worker/kernel/model.js';
import { CORRECTED_PROFILE } from '../../../worker/kernel/profile.js';
import { TimeHandler } from '../../../worker/kernel/time-handler.js';

export function correctedContext(log = new SimLog('error')): ModelContext {
  return { time: new TimeHandler(), log, epsrel: 0.05, epsabs: 0.05, quirks: CORRECTED_PROFILE.quirks, models: [] };
}

// Repeats a refresh: quickly while something is running, slowly when all is quiet (so runs
// submitted elsewhere still show up), and never two at once.

export class Poller {
  /**
   * @param {() => Promise<boolean>} refresh resolves to whether something is still active
   * @param {{activeMs?: number, idleMs?: number}} intervals
   */
  constructor(refresh, { activeMs = 1000, idleMs = 10000 } = {}) {
    this.refresh = refresh;
    this.activeMs = activeMs;
    this.idleMs = idleMs;
    this.timer = null;
    this.stopped = true;
    this.inFlight = false;
    this.again = false;
  }

  start() {
    this.stopped = false;
    this.tick();
  }

  /** Refresh now (after a submit or a cancel) instead of at the next tick. */
  poke() {
    if (this.stopped) return;
    clearTimeout(this.timer);
    this.tick();
  }

  stop() {
    this.stopped = true;
    clearTimeout(this.timer);
  }

  async tick() {
    if (this.inFlight) {
      this.again = true;
      return;
    }
    this.inFlight = true;
    let active = true;
    try {
      active = await this.refresh();
    } catch {
      active = false;
    } finally {
      this.inFlight = false;
    }
    if (this.stopped) return;
    clearTimeout(this.timer);
    if (this.again) {
      this.again = false;
      this.tick();
      return;
    }
    this.timer = setTimeout(() => this.tick(), active ? this.activeMs : this.idleMs);
  }
}

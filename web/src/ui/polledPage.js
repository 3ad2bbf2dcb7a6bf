// The shape of a page about one thing the server is working on (a run, a sweep, a calibration):
// a way back, a header, the page's own body, refreshed by the one Poller every second while the
// thing is active and every minute once it has ended. A thing that is gone (404) stops the polls;
// any other failure is shown in the header and tried again.

import { isActive } from "../api/client.js";
import { h, replaceContent } from "./dom.js";
import { Poller } from "./poller.js";

/**
 * @param {object} page
 * @param {string} page.name how the thing is called in its title ("Run", "Sweep", "Calibration")
 * @param {number} page.id
 * @param {{class: string, dataset: object}} page.section the page's element's attributes
 * @param {{href: string, text: string}} page.back
 * @param {HTMLElement} page.header where the page shows the thing's title and facts
 * @param {HTMLElement[]} page.body what follows the header
 * @param {(id: number) => Promise<object>} page.load
 * @param {(thing: object) => void | Promise<void>} page.show
 * @param {() => void} [page.destroy] frees what show drew (plots)
 * @returns {{element: HTMLElement, poke: () => void, stop: () => void}}
 */
export function createPolledPage({ name, id, section, back, header, body, load, show, destroy }) {
  const element = h("section", section, h("p", {}, h("a", back)), header, body);

  async function refresh() {
    let thing;
    try {
      thing = await load(id);
    } catch (error) {
      replaceContent(
        header,
        h("h2", { text: `${name} ${id}` }),
        h("p", { class: "failure", role: "alert", text: error.message }),
      );
      return error.status !== 404;
    }
    await show(thing);
    return isActive(thing.status);
  }

  const poller = new Poller(refresh, { activeMs: 1000, idleMs: 60000 });
  poller.start();
  return {
    element,
    poke: () => poller.poke(),
    stop() {
      poller.stop();
      destroy?.();
    },
  };
}

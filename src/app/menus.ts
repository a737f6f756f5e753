/**
 * The menu bar: a button opens its list, arrow keys move between items, Escape closes and gives
 * focus back, a click outside closes. Items carry `data-command` (sent to the simulator as
 * typed, as Java OSK's menu items sent their label) or `data-action` (handled by the app).
 */
export interface MenuHandlers {
  command(line: string): void;
  action(name: string): void;
}

export function installMenus(bar: HTMLElement, handlers: MenuHandlers): void {
  const menus = [...bar.querySelectorAll<HTMLElement>('.menu')];
  const close = (menu: HTMLElement) => {
    menu.querySelector('.menu-list')!.setAttribute('hidden', '');
    menu.querySelector('.menu-button')!.setAttribute('aria-expanded', 'false');
  };
  const items = (menu: HTMLElement) => [...menu.querySelectorAll<HTMLButtonElement>('[role=menuitem]')];

  for (const menu of menus) {
    const button = menu.querySelector<HTMLButtonElement>('.menu-button')!;
    const list = menu.querySelector<HTMLElement>('.menu-list')!;
    const open = (focusFirst: boolean) => {
      menus.filter((m) => m !== menu).forEach(close);
      list.removeAttribute('hidden');
      button.setAttribute('aria-expanded', 'true');
      if (focusFirst) items(menu)[0]?.focus();
    };
    button.addEventListener('click', () => (list.hidden ? open(false) : close(menu)));
    button.addEventListener('keydown', (e) => {
      if (e.key === 'ArrowDown') {
        e.preventDefault();
        open(true);
      }
    });
    list.addEventListener('keydown', (e) => {
      const all = items(menu);
      const at = all.indexOf(document.activeElement as HTMLButtonElement);
      if (e.key === 'ArrowDown' || e.key === 'ArrowUp') {
        e.preventDefault();
        all[(at + (e.key === 'ArrowDown' ? 1 : all.length - 1)) % all.length]?.focus();
      } else if (e.key === 'Escape') {
        button.focus();
      }
    });
    list.addEventListener('click', (e) => {
      const item = (e.target as HTMLElement).closest<HTMLElement>('[role=menuitem]');
      if (!item) return;
      close(menu);
      if (item.dataset['command']) handlers.command(item.dataset['command']);
      else if (item.dataset['action']) handlers.action(item.dataset['action']);
    });
  }
  document.addEventListener('click', (e) => {
    for (const m of menus) if (!m.contains(e.target as Node)) close(m);
  });
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape') menus.forEach(close);
  });
}

/** A toolbar button (panel headers, the schematic, the variable sheet, the editor). */
export function button(label: string, testId: string, title: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = label;
  b.title = title;
  b.dataset['testid'] = testId;
  b.addEventListener('click', onClick);
  return b;
}

/** Saving files from the page (result table, log, plot PNG/CSV) and OSK's time stamp format. */

export function download(blob: Blob, fileName: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = fileName;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** `yyyy-MM-ddTHH:mm:ss.SSS` in UTC, as OSK writes the mission time. */
export function isoStamp(ms: number): string {
  return new Date(ms).toISOString().slice(0, 23);
}

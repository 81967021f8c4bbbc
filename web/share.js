// Moving text out of the page: to the clipboard, and to a file.

// Copies `text`; false where the page has no clipboard (the caller then
// leaves it in a box to copy by hand).
export async function copyText(text) {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}

// Downloads `text` as the file `name` of MIME type `type`.
export function downloadText(text, type, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  a.click();
  URL.revokeObjectURL(a.href);
}

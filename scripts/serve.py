"""Serves the static site for `make play` and the browser tests.

Usage: python3 scripts/serve.py [PORT] [DIR] [--prefix /PATH/]
(default 8000, dist/ of the repository, prefix /). With a prefix the site
is served only under it, as a host would serve it from a sub-path
(https://host/knockabout/); everything else is 404. .wasm goes out as
application/wasm (needed for streaming compilation) and nothing is cached,
so a rebuild shows up on reload.
"""
import functools
import http.server
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class Handler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {
        **http.server.SimpleHTTPRequestHandler.extensions_map,
        ".wasm": "application/wasm",
        ".js": "text/javascript",
        ".mjs": "text/javascript",
    }
    prefix = "/"

    def translate_path(self, path):
        if not path.startswith(self.prefix):
            return os.path.join(self.directory, "\0not-served")
        return super().translate_path("/" + path[len(self.prefix):])

    def end_headers(self):
        self.send_header("Cache-Control", "no-store")
        super().end_headers()


def main():
    args = sys.argv[1:]
    prefix = "/"
    if "--prefix" in args:
        i = args.index("--prefix")
        prefix = "/" + args[i + 1].strip("/") + "/" if args[i + 1].strip("/") else "/"
        del args[i:i + 2]
    port = int(args[0]) if args else 8000
    directory = os.path.abspath(args[1]) if len(args) > 1 else os.path.join(ROOT, "dist")
    if not os.path.isfile(os.path.join(directory, "index.html")):
        sys.exit(f"serve: {directory} has no index.html (run make dist)")
    Handler.prefix = prefix
    handler = functools.partial(Handler, directory=directory)
    with http.server.ThreadingHTTPServer(("127.0.0.1", port), handler) as server:
        print(f"\n  Knockabout is at  http://127.0.0.1:{port}{prefix}\n  (serving {directory}; Ctrl-C to stop)\n",
              flush=True)
        try:
            server.serve_forever()
        except KeyboardInterrupt:
            pass


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Static server for www/ (scripts/serve.sh, scripts/test-browser.sh): python3's http.server
with gzip, as any static host serves text and wasm. A response is gzipped when the client
accepts it and the file is compressible (JS, CSS, HTML, JSON, SVG, wasm); the compressed bytes
are cached per file and modification time. No dependency beyond the Python standard library.

Usage: python3 scripts/serve.py PORT [--bind HOST] [--directory DIR]
"""
import argparse
import functools
import gzip
import http.server
import io
import os

COMPRESSIBLE = {".js", ".mjs", ".css", ".html", ".json", ".svg", ".wasm", ".ts", ".txt", ".md"}
_cache = {}


class Handler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, ".wasm": "application/wasm", ".mjs": "text/javascript", ".js": "text/javascript"}

    def send_head(self):
        path = self.translate_path(self.path)
        accepts = "gzip" in (self.headers.get("Accept-Encoding") or "")
        ext = os.path.splitext(path)[1].lower()
        if not accepts or ext not in COMPRESSIBLE or not os.path.isfile(path):
            return super().send_head()
        try:
            st = os.stat(path)
            key = (path, st.st_mtime_ns, st.st_size)
            body = _cache.get(key)
            if body is None:
                with open(path, "rb") as f:
                    body = gzip.compress(f.read(), compresslevel=9, mtime=0)
                _cache[key] = body
        except OSError:
            return super().send_head()
        self.send_response(200)
        self.send_header("Content-Type", self.guess_type(path))
        self.send_header("Content-Encoding", "gzip")
        self.send_header("Vary", "Accept-Encoding")
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Last-Modified", self.date_time_string(int(st.st_mtime)))
        self.end_headers()
        return io.BytesIO(body)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("port", type=int)
    ap.add_argument("--bind", default="127.0.0.1")
    ap.add_argument("--directory", default=os.getcwd())
    a = ap.parse_args()
    handler = functools.partial(Handler, directory=a.directory)
    with http.server.ThreadingHTTPServer((a.bind, a.port), handler) as httpd:
        httpd.serve_forever()


if __name__ == "__main__":
    main()

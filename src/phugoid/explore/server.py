"""The embedded Bokeh server of ``phugoid explore``.

One Bokeh application at ``/`` (:func:`make_document`: an :class:`~phugoid.explore.app.Explorer`, one per
browser session), served by :class:`bokeh.server.server.Server` on ``host:port``
(127.0.0.1 unless told otherwise).  BokehJS is served by the same server from the installed
``bokeh`` package (its ``/static/`` route), so the page needs no network: nothing is fetched
from another host.
"""
from __future__ import annotations

import socket
from functools import partial

from bokeh.application import Application
from bokeh.application.handlers.function import FunctionHandler
from bokeh.server.server import Server

from phugoid.errors import DataError
from phugoid.explore.app import Explorer

__all__ = ["make_server", "make_document", "free_port", "LOOPBACK"]

#: Host names that only this machine reaches.
LOOPBACK = ("127.0.0.1", "localhost", "::1")


def make_document(doc, *, aircraft: str, condition: str | None):
    """Fill a Bokeh document for one browser session (the URL's query overrides the defaults)."""
    args = {}
    ctx = getattr(doc, "session_context", None)
    request = getattr(ctx, "request", None)
    for k, vals in (getattr(request, "arguments", None) or {}).items():
        if vals:
            args[k] = vals[-1].decode("utf-8", "replace") if isinstance(vals[-1], bytes) else str(vals[-1])
    given = "aircraft" in args
    ex = Explorer(doc, aircraft=args.get("aircraft", aircraft),
                  condition=args.get("condition", None if given else condition), query=args,
                  default=aircraft, default_condition=condition)
    doc.add_root(ex.layout)
    doc.title = "phugoid explore"
    return ex


def free_port(host: str = "127.0.0.1") -> int:
    """A port free on ``host`` now (the OS's choice) [-]."""
    with socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


def make_server(aircraft: str, condition: str | None, *, host: str = "127.0.0.1", port: int = 8050,
                io_loop=None) -> Server:
    """The Bokeh server of the explorer, bound but not yet started (call ``.start()``).

    Parameters
    ----------
    aircraft : str
        Built-in name or file path opened by a page without ``?aircraft=``.
    condition : str or None
        Its condition (None: the only one, or the first).
    host : str
        Address to bind; the page is reachable from other machines only when it is not a
        loopback address.
    port : int
        TCP port; 0 picks a free one (``server.port`` tells which).
    io_loop : tornado.ioloop.IOLoop, optional
        The loop to run on (default: the current one).

    Raises
    ------
    DataError
        The port is taken or the address cannot be bound (one line).
    """
    if port == 0:
        port = free_port(host)
    app = Application(FunctionHandler(partial(make_document, aircraft=aircraft, condition=condition)))
    origins = [f"{h}:{port}" for h in dict.fromkeys((host, "127.0.0.1", "localhost"))]
    kw = {"io_loop": io_loop} if io_loop is not None else {}
    try:
        return Server({"/": app}, address=host, port=port, allow_websocket_origin=origins,
                      check_unused_sessions_milliseconds=10000, unused_session_lifetime_milliseconds=60000, **kw)
    except OSError as exc:
        raise DataError(f"--port {port}: cannot listen on {host}:{port} ({exc.strerror or exc}); "
                        f"give another --port (or 0 for a free one)") from None

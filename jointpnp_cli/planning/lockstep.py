"""Lockstep batching: several threads each run their own sequential algorithm (here: one scipy L-BFGS-B solve
per initialisation), and every function evaluation they ask for is gathered into ONE batched call.

A round runs when every still-active client has posted a request (a client that finishes calls :meth:`leave`),
so each round holds exactly the clients still running: the batches, and therefore the results, do not depend
on thread timing. The batched function runs in the thread of the last client to arrive, under the lock.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence
from typing import Generic, TypeVar

Req = TypeVar("Req")
Res = TypeVar("Res")


class Lockstep(Generic[Req, Res]):
    """Gathers one request per active client into one call ``batch_fn(requests in client order) -> responses``
    (a response that is an exception is raised in its client)."""

    def __init__(self, batch_fn: Callable[[Sequence[Req]], Sequence[Res | BaseException]], clients: int):
        self._fn = batch_fn
        self._active = clients
        self._cond = threading.Condition()
        self._pending: dict[int, Req] = {}
        self._done: dict[int, Res | BaseException] = {}
        self.rounds = 0  # batched calls made

    def call(self, client: int, request: Req) -> Res:
        """Post ``request`` for ``client`` and block until its round has run; re-raises the batch's exception."""
        with self._cond:
            self._pending[client] = request
            self._maybe_run()
            self._cond.wait_for(lambda: client in self._done)
            out = self._done.pop(client)
        if isinstance(out, BaseException):
            raise out
        return out

    def leave(self) -> None:
        """A client is finished: rounds no longer wait for it."""
        with self._cond:
            self._active -= 1
            self._maybe_run()

    def _maybe_run(self) -> None:
        if not self._pending or len(self._pending) < self._active:
            return
        clients = sorted(self._pending)
        requests = [self._pending.pop(c) for c in clients]
        self.rounds += 1
        try:
            responses: Sequence[Res | BaseException] = list(self._fn(requests))
            if len(responses) != len(requests):
                raise ValueError(f"batch function returned {len(responses)} responses for {len(requests)} requests")
        except Exception as exc:  # every client of the round gets the error (and none is left waiting)
            responses = [exc] * len(clients)
        self._done.update(zip(clients, responses, strict=True))
        self._cond.notify_all()

"""Benchmarks: the paper's §2 experiment (:mod:`.paper`) and stage timings (:mod:`.scale`).

Seeded instances come from :mod:`.instances`; rows, tables and files from :mod:`.runs`,
:mod:`.table` and :mod:`.outputs`; log-log slopes from :mod:`.fit`.
"""

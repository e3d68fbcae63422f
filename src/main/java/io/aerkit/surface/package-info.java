/**
 * Per-pixel time surfaces and event buffers shared by algorithms: {@link
 * io.aerkit.surface.TimestampSurface} (the latest event time per pixel and polarity, with the
 * normalised Sobel gradient of a surface at a pixel) and {@link io.aerkit.surface.EventRingBuffer}
 * (the last N events, purged by count). ELiSeD ({@code io.aerkit.lines}) is built on them; the
 * coming trackers and marker decoder are meant to be too. Depends on {@code io.aerkit.pipeline}
 * only for the state a filter saves ({@code StateWriter}/{@code StateReader}).
 */
package io.aerkit.surface;

package io.aerkit.io.ecd;

import io.aerkit.event.Frame;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.awt.image.DataBufferUShort;
import java.awt.image.WritableRaster;

/** Conversions between PNG images (via ImageIO) and {@link Frame}s without loss for gray 8/16-bit and BGR. */
final class EcdImages {
    private EcdImages() { }

    /** A frame of the image stamped {@code tUs}; the dataset has no exposure times, so start = end = t. */
    static Frame toFrame(BufferedImage img, long tUs) {
        int w = img.getWidth();
        int h = img.getHeight();
        switch (img.getType()) {
            case BufferedImage.TYPE_BYTE_GRAY -> {
                byte[] src = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
                return Frame.of8Bit(tUs, tUs, tUs, w, h, 1, 0, 0, src.clone());
            }
            case BufferedImage.TYPE_USHORT_GRAY -> {
                short[] src = ((DataBufferUShort) img.getRaster().getDataBuffer()).getData();
                return Frame.of16Bit(tUs, tUs, tUs, w, h, 1, 0, 0, src.clone());
            }
            default -> {
                // colour or palette PNGs: read the RGB values and store them as BGR
                byte[] bgr = new byte[w * h * 3];
                for (int y = 0; y < h; y++) {
                    for (int x = 0; x < w; x++) {
                        int rgb = img.getRGB(x, y);
                        int i = (y * w + x) * 3;
                        bgr[i] = (byte) rgb;
                        bgr[i + 1] = (byte) (rgb >> 8);
                        bgr[i + 2] = (byte) (rgb >> 16);
                    }
                }
                return Frame.of8Bit(tUs, tUs, tUs, w, h, 3, 0, 0, bgr);
            }
        }
    }

    /** The image of a 1-channel (8 or 16 bit) or 3-channel 8-bit frame, or null for other layouts. */
    static BufferedImage toImage(Frame f) {
        int w = f.width();
        int h = f.height();
        if (w == 0 || h == 0) return null;
        if (f.channels() == 1 && f.bitsPerSample() == 8) {
            BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_BYTE_GRAY);
            byte[] dst = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
            System.arraycopy(f.data8(), 0, dst, 0, dst.length);
            return img;
        }
        if (f.channels() == 1) {
            BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_USHORT_GRAY);
            short[] dst = ((DataBufferUShort) img.getRaster().getDataBuffer()).getData();
            System.arraycopy(f.data16(), 0, dst, 0, dst.length);
            return img;
        }
        if (f.channels() == 3 && f.bitsPerSample() == 8) {
            BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_3BYTE_BGR);
            WritableRaster r = img.getRaster();
            byte[] dst = ((DataBufferByte) r.getDataBuffer()).getData();
            System.arraycopy(f.data8(), 0, dst, 0, dst.length);
            return img;
        }
        return null;
    }
}

package io.aerkit.segment;

import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.triangulate.IncrementalDelaunayTriangulator;
import org.locationtech.jts.triangulate.quadedge.QuadEdge;
import org.locationtech.jts.triangulate.quadedge.QuadEdgeSubdivision;
import org.locationtech.jts.triangulate.quadedge.Vertex;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The graph over a window's events that the smoothness term runs on (after EMSGC): a Delaunay
 * triangulation (JTS) of the active pixels, each of its edges no longer than {@code maxEdgePx}
 * joining the latest events of its two pixels, and temporal links joining the consecutive events
 * of each pixel. Edges are stored as pairs of event indices with a weight.
 *
 * <p>JTS's triangulation of the ~8 000 active pixels of a 15 000-event window takes 150–250 ms
 * here (VM-B, shared), more than the whole budget of a window, so the default graph is
 * {@link #neighbours}: the same pixels joined to their nearest active neighbours in four
 * directions, which is what the triangulation's edges of at most {@code maxEdgePx} are on a grid.
 */
final class SpatioTemporalGraph {
    int edges;
    int[] a = new int[0];
    int[] b = new int[0];
    float[] weight = new float[0];
    private int[] lastAt = new int[0];

    /** Builds the graph of events {@code 0..n)} (in time order) on a {@code width}-wide sensor. */
    void build(short[] xs, short[] ys, int n, int width, int height, double maxEdgePx, double spatialWeight,
               double temporalWeight, boolean delaunay) {
        edges = 0;
        if (lastAt.length < width * height) lastAt = new int[width * height];
        Arrays.fill(lastAt, -1);
        int[] pixels = new int[Math.min(n, width * height)];
        int np = 0;
        for (int e = 0; e < n; e++) {
            int p = ys[e] * width + xs[e];
            int prev = lastAt[p];
            if (prev < 0) pixels[np++] = p;
            else add(prev, e, (float) temporalWeight);
            lastAt[p] = e;
        }
        if (np < 3) return;
        Arrays.sort(pixels, 0, np);
        if (!delaunay) {
            neighbours(pixels, np, width, height, maxEdgePx, (float) spatialWeight);
            return;
        }
        // pixel centres lie on a grid, where Delaunay is degenerate (four cocircular points per
        // square); a fixed sub-pixel jitter per pixel picks one of the equivalent triangulations
        // and keeps JTS's incremental insertion off its degenerate paths
        List<Vertex> sites = new ArrayList<>(np);
        for (int k = 0; k < np; k++) {
            int p = pixels[k];
            int hsh = p * 0x9E3779B1;
            double jx = ((hsh >>> 8) & 0xFF) / 255.0 * 0.02 - 0.01;
            double jy = ((hsh >>> 16) & 0xFF) / 255.0 * 0.02 - 0.01;
            sites.add(new Vertex(p % width + jx, p / width + jy));
        }
        QuadEdgeSubdivision sub = new QuadEdgeSubdivision(new Envelope(-1, width, -1, height), 1e-6);
        new IncrementalDelaunayTriangulator(sub).insertSites(sites);
        double max2 = maxEdgePx * maxEdgePx;
        for (Object o : sub.getPrimaryEdges(false)) {
            QuadEdge q = (QuadEdge) o;
            Coordinate c0 = q.orig().getCoordinate();
            Coordinate c1 = q.dest().getCoordinate();
            double dx = c0.x - c1.x;
            double dy = c0.y - c1.y;
            if (dx * dx + dy * dy > max2) continue;
            int p0 = (int) Math.round(c0.y) * width + (int) Math.round(c0.x);
            int p1 = (int) Math.round(c1.y) * width + (int) Math.round(c1.x);
            add(lastAt[p0], lastAt[p1], (float) spatialWeight);
        }
    }

    /**
     * The fast alternative to the triangulation: each active pixel is joined to the nearest active
     * pixel (within {@code maxEdgePx}) in each of four directions of the forward half-plane (right,
     * down-right, down, down-left), which on a pixel grid gives the triangulation's short edges
     * (in dense regions the 8-neighbourhood) without its cost.
     */
    private void neighbours(int[] pixels, int np, int width, int height, double maxEdgePx, float wgt) {
        int r = (int) Math.floor(maxEdgePx);
        int[][] dirs = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}};
        for (int k = 0; k < np; k++) {
            int p = pixels[k];
            int x = p % width;
            int y = p / width;
            for (int[] d : dirs) {
                for (int s = 1; s <= r; s++) {
                    int xx = x + d[0] * s;
                    int yy = y + d[1] * s;
                    if (xx < 0 || xx >= width || yy >= height) break;
                    if (s * s * (d[0] * d[0] + d[1] * d[1]) > maxEdgePx * maxEdgePx) break;
                    int q = lastAt[yy * width + xx];
                    if (q >= 0) { add(lastAt[p], q, wgt); break; }
                }
            }
        }
    }

    private void add(int i, int j, float wgt) {
        if (edges == a.length) {
            int c = Math.max(1024, a.length * 2);
            a = Arrays.copyOf(a, c);
            b = Arrays.copyOf(b, c);
            weight = Arrays.copyOf(weight, c);
        }
        a[edges] = i;
        b[edges] = j;
        weight[edges] = wgt;
        edges++;
    }
}

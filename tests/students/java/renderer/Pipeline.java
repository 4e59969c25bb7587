package renderer;

import java.awt.Color;

/**
 * The assignment's Pipeline methods, written for PipeStep's test of its stage report: correct,
 * or with one of two bugs students write (the system property pipestep.bug):
 * "cull-sign", isHidden testing n.z < 0; "edge-rows", computeEdgeList starting at (int) ymin
 * and walking each edge from its top vertex's x at the row (int) y truncates it to.
 */
public class Pipeline {
    static final String BUG = System.getProperty("pipestep.bug", "");

    public static Vector3D getNormal(Scene.Polygon poly) {
        Vector3D[] v = poly.getVertices();
        return v[1].minus(v[0]).crossProduct(v[2].minus(v[1]));
    }

    public static boolean isHidden(Scene.Polygon poly) {
        float nz = getNormal(poly).z;
        return BUG.equals("cull-sign") ? nz < 0 : nz > 0;
    }

    public static Color getShading(Scene.Polygon poly, Vector3D lightDirection, Color lightColor,
            Color ambientLight) {
        Vector3D n = getNormal(poly).unitVector();
        float cos = Math.max(0f, n.dotProduct(lightDirection.unitVector()));
        Color r = poly.getReflectance();
        int[] a = {ambientLight.getRed(), ambientLight.getGreen(), ambientLight.getBlue()};
        int[] l = {lightColor.getRed(), lightColor.getGreen(), lightColor.getBlue()};
        int[] refl = {r.getRed(), r.getGreen(), r.getBlue()};
        int[] out = new int[3];
        for (int c = 0; c < 3; c++) {
            double light = (a[c] + l[c] * cos) / 255.0;
            out[c] = (int) Math.min(255, 255 * (light * refl[c] / 255.0) + 1e-9);
        }
        return new Color(out[0], out[1], out[2]);
    }

    public static EdgeList computeEdgeList(Scene.Polygon poly) {
        Vector3D[] v = poly.getVertices();
        float ymin = Math.min(v[0].y, Math.min(v[1].y, v[2].y));
        float ymax = Math.max(v[0].y, Math.max(v[1].y, v[2].y));
        boolean bug = BUG.equals("edge-rows");
        EdgeList e = new EdgeList(bug ? (int) ymin : (int) Math.ceil(ymin), (int) Math.floor(ymax),
                ymax);
        for (int k = 0; k < 3; k++) {
            Vector3D a = v[k], b = v[(k + 1) % 3];
            if (a.y > b.y) {
                Vector3D t = a;
                a = b;
                b = t;
            }
            if (a.y == b.y)
                continue;
            float slopeX = (b.x - a.x) / (b.y - a.y), slopeZ = (b.z - a.z) / (b.y - a.y);
            if (bug) { // x = a.x at row (int) a.y, then a slope a row
                float x = a.x, z = a.z;
                for (int y = (int) a.y; y <= (int) Math.floor(b.y); y++, x += slopeX, z += slopeZ)
                    e.cross(y, x, z);
                continue;
            }
            for (int y = (int) Math.ceil(a.y); y <= b.y; y++)
                e.cross(y, a.x + (y - a.y) * slopeX, a.z + (y - a.y) * slopeZ);
        }
        return e;
    }

    public static void computeZBuffer(Color[][] zbuffer, float[][] zdepth, EdgeList e,
            Color colour) {
        int width = zbuffer.length, height = zbuffer[0].length;
        for (int y = Math.max(0, e.getStartY()); y <= Math.min(height - 1, e.getEndY()); y++) {
            if (y >= e.ymax) // the row at the bottom itself is not drawn: ymin <= y < ymax
                continue;
            float xl = e.getLeftX(y), xr = e.getRightX(y);
            float slope = xr > xl ? (e.getRightZ(y) - e.getLeftZ(y)) / (xr - xl) : 0f;
            for (int x = Math.max(0, (int) Math.ceil(xl)); x < Math.min(width, Math.ceil(xr)); x++) {
                float z = e.getLeftZ(y) + (x - xl) * slope;
                if (z < zdepth[x][y]) {
                    zdepth[x][y] = z;
                    zbuffer[x][y] = colour;
                }
            }
        }
    }
}

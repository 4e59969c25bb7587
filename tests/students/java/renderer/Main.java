package renderer;

import java.awt.Color;
import java.io.File;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.List;

/**
 * Renders a scene of the course's format A as the assignment's renderer does (no rotation; the
 * scene scaled to fit the window and centred) and writes its numbers with PipeStepFiles.
 *
 *     java renderer.Main SCENE FOLDER WIDTH HEIGHT
 */
public class Main {
    public static void main(String[] args) throws Exception {
        List<String> lines = new ArrayList<>();
        for (String line : Files.readAllLines(new File(args[0]).toPath()))
            if (!line.trim().isEmpty())
                lines.add(line.trim());
        int width = Integer.parseInt(args[2]), height = Integer.parseInt(args[3]);
        String[] l = lines.get(0).split("\\s+");
        Vector3D light = new Vector3D(Float.parseFloat(l[0]), Float.parseFloat(l[1]),
                Float.parseFloat(l[2]));
        List<double[]> raw = new ArrayList<>();
        double minX = Double.MAX_VALUE, maxX = -Double.MAX_VALUE;
        double minY = Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
        for (String line : lines.subList(1, lines.size())) {
            String[] f = line.split("\\s+");
            double[] p = new double[12];
            for (int i = 0; i < 12; i++)
                p[i] = Double.parseDouble(f[i]);
            for (int k = 0; k < 3; k++) {
                minX = Math.min(minX, p[3 * k]);
                maxX = Math.max(maxX, p[3 * k]);
                minY = Math.min(minY, p[3 * k + 1]);
                maxY = Math.max(maxY, p[3 * k + 1]);
            }
            raw.add(p);
        }
        double s = Math.min(width / (maxX - minX), height / (maxY - minY));
        double tx = (width - s * (maxX - minX)) / 2 - s * minX;
        double ty = (height - s * (maxY - minY)) / 2 - s * minY;
        List<Scene.Polygon> polygons = new ArrayList<>();
        for (double[] p : raw) {
            Vector3D[] v = new Vector3D[3];
            for (int k = 0; k < 3; k++)
                v[k] = new Vector3D((float) (s * p[3 * k] + tx), (float) (s * p[3 * k + 1] + ty),
                        (float) (s * p[3 * k + 2]));
            polygons.add(new Scene.Polygon(v[0], v[1], v[2],
                    new Color((int) p[9], (int) p[10], (int) p[11])));
        }
        Scene scene = new Scene(polygons, light);
        PipeStepFiles.write(new File(args[1]), scene, new Color(255, 255, 255),
                new Color(128, 128, 128), width, height, Pipeline::getNormal);
    }
}

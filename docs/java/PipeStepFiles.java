package renderer;

import java.awt.Color;
import java.awt.image.BufferedImage;
import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.Arrays;
import java.util.List;
import java.util.function.Function;
import javax.imageio.ImageIO;

/**
 * Writes your renderer's own numbers for PipeStep to check stage by stage:
 * pipestep-cli diff SNAPSHOT FOLDER. Call it with the scene after your rotate,
 * scale and translate; it runs your isHidden, getShading, computeEdgeList and
 * computeZBuffer, and writes polygons.csv, edges.csv, depth.npy and image.png.
 */
public class PipeStepFiles {

    public static void write(File folder, Scene scene, Color lightColor, Color ambientLight,
            int width, int height) throws IOException {
        write(folder, scene, lightColor, ambientLight, width, height, null);
    }

    /** The same, with your normal of each polygon (for example your getNormal) as well. */
    public static void write(File folder, Scene scene, Color lightColor, Color ambientLight,
            int width, int height, Function<Scene.Polygon, Vector3D> normal) throws IOException {
        folder.mkdirs();
        List<Scene.Polygon> polygons = scene.getPolygons();
        Color[][] zbuffer = new Color[width][height];
        float[][] zdepth = new float[width][height];
        for (float[] column : zdepth)
            Arrays.fill(column, Float.POSITIVE_INFINITY);
        StringBuilder table = new StringBuilder("polygon,status,nx,ny,nz,r,g,b\n");
        StringBuilder edges = new StringBuilder("polygon,y,xL,zL,xR,zR\n");
        for (int p = 0; p < polygons.size(); p++) {
            Scene.Polygon poly = polygons.get(p);
            Vector3D n = normal == null ? null : normal.apply(poly);
            String ns = n == null ? ",," : n.x + "," + n.y + "," + n.z;
            if (Pipeline.isHidden(poly)) {
                table.append(p).append(",culled,").append(ns).append(",,,\n");
                continue;
            }
            Color c = Pipeline.getShading(poly, scene.getLight(), lightColor, ambientLight);
            table.append(p).append(",visible,").append(ns).append(',').append(c.getRed() / 255.0)
                    .append(',').append(c.getGreen() / 255.0).append(',')
                    .append(c.getBlue() / 255.0).append('\n');
            EdgeList e = Pipeline.computeEdgeList(poly);
            for (int y = e.getStartY(); y <= e.getEndY(); y++)
                edges.append(p).append(',').append(y).append(',').append(e.getLeftX(y))
                        .append(',').append(e.getLeftZ(y)).append(',').append(e.getRightX(y))
                        .append(',').append(e.getRightZ(y)).append('\n');
            Pipeline.computeZBuffer(zbuffer, zdepth, e, c);
        }
        Files.write(new File(folder, "polygons.csv").toPath(),
                table.toString().getBytes(StandardCharsets.UTF_8));
        Files.write(new File(folder, "edges.csv").toPath(),
                edges.toString().getBytes(StandardCharsets.UTF_8));

        // depth.npy: NumPy's format, little-endian floats a[y][x].
        String header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + height + ", "
                + width + "), }";
        while ((10 + header.length() + 1) % 16 != 0)
            header += " ";
        header += "\n";
        ByteBuffer npy = ByteBuffer.allocate(10 + header.length() + 4 * width * height)
                .order(ByteOrder.LITTLE_ENDIAN);
        npy.put((byte) 0x93).put("NUMPY".getBytes(StandardCharsets.US_ASCII));
        npy.put((byte) 1).put((byte) 0).putShort((short) header.length());
        npy.put(header.getBytes(StandardCharsets.US_ASCII));
        for (int y = 0; y < height; y++)
            for (int x = 0; x < width; x++)
                npy.putFloat(zdepth[x][y]);
        try (OutputStream out = new FileOutputStream(new File(folder, "depth.npy"))) {
            out.write(npy.array());
        }

        // image.png: where nothing was drawn, the course's grey background.
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < height; y++)
            for (int x = 0; x < width; x++)
                image.setRGB(x, y, (zbuffer[x][y] == null ? new Color(128, 128, 128)
                        : zbuffer[x][y]).getRGB());
        ImageIO.write(image, "png", new File(folder, "image.png"));
    }
}

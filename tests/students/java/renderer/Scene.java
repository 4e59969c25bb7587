package renderer;

import java.awt.Color;
import java.util.List;

/** The polygons and the light, as the assignment's skeleton has them. */
public class Scene {
    public static class Polygon {
        final Vector3D[] vertices;
        final Color reflectance;

        public Polygon(Vector3D a, Vector3D b, Vector3D c, Color reflectance) {
            this.vertices = new Vector3D[] {a, b, c};
            this.reflectance = reflectance;
        }

        public Vector3D[] getVertices() {
            return vertices;
        }

        public Color getReflectance() {
            return reflectance;
        }
    }

    private final List<Polygon> polygons;
    private final Vector3D light;

    public Scene(List<Polygon> polygons, Vector3D light) {
        this.polygons = polygons;
        this.light = light;
    }

    public List<Polygon> getPolygons() {
        return polygons;
    }

    public Vector3D getLight() {
        return light;
    }
}

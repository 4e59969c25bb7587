package renderer;

/** A point or a direction, as the assignment's skeleton has it: three floats. */
public class Vector3D {
    public final float x, y, z;

    public Vector3D(float x, float y, float z) {
        this.x = x;
        this.y = y;
        this.z = z;
    }

    public Vector3D minus(Vector3D o) {
        return new Vector3D(x - o.x, y - o.y, z - o.z);
    }

    public Vector3D crossProduct(Vector3D o) {
        return new Vector3D(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x);
    }

    public float dotProduct(Vector3D o) {
        return x * o.x + y * o.y + z * o.z;
    }

    public float mag() {
        return (float) Math.sqrt(x * x + y * y + z * z);
    }

    public Vector3D unitVector() {
        float m = mag();
        return new Vector3D(x / m, y / m, z / m);
    }
}

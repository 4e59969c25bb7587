package renderer;

/** Each row's left and right x and z from startY to endY, both included. */
public class EdgeList {
    final int startY, endY;
    final float ymax; // the polygon's bottom: a row at exactly ymax is listed, not drawn
    final float[] leftX, rightX, leftZ, rightZ;

    public EdgeList(int startY, int endY, float ymax) {
        this.startY = startY;
        this.endY = endY;
        this.ymax = ymax;
        int rows = Math.max(0, endY - startY + 1);
        leftX = new float[rows];
        rightX = new float[rows];
        leftZ = new float[rows];
        rightZ = new float[rows];
        java.util.Arrays.fill(leftX, Float.POSITIVE_INFINITY);
        java.util.Arrays.fill(rightX, Float.NEGATIVE_INFINITY);
    }

    public int getStartY() {
        return startY;
    }

    public int getEndY() {
        return endY;
    }

    public float getLeftX(int y) {
        return leftX[y - startY];
    }

    public float getRightX(int y) {
        return rightX[y - startY];
    }

    public float getLeftZ(int y) {
        return leftZ[y - startY];
    }

    public float getRightZ(int y) {
        return rightZ[y - startY];
    }

    /** Takes a crossing of row y: the leftmost and the rightmost are kept. */
    void cross(int y, float x, float z) {
        int i = y - startY;
        if (i < 0 || i >= leftX.length)
            return;
        if (x < leftX[i]) {
            leftX[i] = x;
            leftZ[i] = z;
        }
        if (x > rightX[i]) {
            rightX[i] = x;
            rightZ[i] = z;
        }
    }
}

// SPDX-License-Identifier: MIT
// The scene readers: what the course files look like, and every kind of bad input, each with
// the message a user sees and nothing loaded.
#include "scenecheck.h"
#include "sceneloader.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <unistd.h>

using namespace pipestep;

class TestSceneLoader : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void formatAWithCrlfAndTrailingSpaces();
    void formatBWithoutFinalNewline();
    void polygonsOfMoreThanThreeVertices();
    void blankLinesAreSkipped();
    void nonUnitLightIsKeptAndWarned();
    void objTriangulatedWithMaterials();
    void objWithoutMaterialIsGrey();
    void objByContentWhateverTheName();
    void objWithOrWithoutMaterialsReadsTheSameCorners();
    void aQuadIsSplitAlongItsShorterDiagonal();
    void aMaterialFileThatCannotBeReadIsAWarning();
    void aFaceThatIsNotFlatIsAWarning();
    void badInput_data();
    void badInput();
    void missingFile();
    void folderIsNotAScene();
    void unreadableFile();
    void hugeLine();
    void failureKeepsThePreviousScene();

private:
    QString write(const QString& name, const QByteArray& bytes);
    QTemporaryDir m_dir;
};

void TestSceneLoader::initTestCase()
{
    QVERIFY(m_dir.isValid());
}

QString TestSceneLoader::write(const QString& name, const QByteArray& bytes)
{
    const QString path = m_dir.filePath(name);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return {};
    file.write(bytes);
    return path;
}

void TestSceneLoader::formatAWithCrlfAndTrailingSpaces()
{
    const QString path = write("a.txt", "0.4 -0.5 0.7681\r\n"
                                        "1 2 -3 4 5 -6 7 8 -9 255 128 0 \r\n"
                                        "-1.5 0 0 0 1 0 1 0 0 10 20 30\r\n");
    Scene scene;
    LoadError error;
    QVERIFY2(loadScene(path, scene, error), qPrintable(error.message()));
    QCOMPARE(scene.format, std::string("comp261-a"));
    QCOMPARE(scene.polygons.size(), size_t(2));
    QCOMPARE(scene.lights.size(), size_t(1));
    QCOMPARE(scene.lights[0].direction, glm::dvec3(0.4, -0.5, 0.7681));
    QCOMPARE(scene.lights[0].sourceLine, 1);
    QCOMPARE(scene.vertex(0, 2), glm::dvec3(7, 8, -9));
    QCOMPARE(scene.polygons[0].reflectance, glm::dvec3(255, 128, 0));
    QCOMPARE(scene.polygons[1].sourceLine, 3);
    QCOMPARE(scene.vertex(1, 0), glm::dvec3(-1.5f, 0, 0));
}

void TestSceneLoader::formatBWithoutFinalNewline()
{
    const QString path =
        write("b.txt", "2\n"
                       "200,0,0,300.0,20.0,100.0,370.0,200.0,150.0,390.0,110.0,10.0\n"
                       "0, 200, 0, 1, 2, 3, 4, 5, 6, 7, 8, -9\n"
                       "0.7,-0.5,-0.509905");
    Scene scene;
    LoadError error;
    QVERIFY2(loadScene(path, scene, error), qPrintable(error.message()));
    QCOMPARE(scene.format, std::string("comp261-b"));
    QCOMPARE(scene.polygons.size(), size_t(2));
    QCOMPARE(scene.polygons[0].reflectance, glm::dvec3(200, 0, 0));
    QCOMPARE(scene.vertex(0, 0), glm::dvec3(300, 20, 100));
    QCOMPARE(scene.vertex(1, 2), glm::dvec3(7, 8, -9));
    QCOMPARE(scene.lights[0].direction, glm::dvec3(0.7, -0.5, -0.509905));
    QCOMPARE(scene.lights[0].sourceLine, 4);
}

void TestSceneLoader::polygonsOfMoreThanThreeVertices()
{
    // A square: four vertices, 15 numbers.
    const QString path = write("quad.txt", "0 0 -1\n0 0 0 0 10 0 10 10 0 10 0 0 50 60 70\n");
    Scene scene;
    LoadError error;
    QVERIFY2(loadScene(path, scene, error), qPrintable(error.message()));
    QCOMPARE(scene.polygons[0].vertexCount, 4u);
    QCOMPARE(scene.polygons[0].reflectance, glm::dvec3(50, 60, 70));
}

void TestSceneLoader::blankLinesAreSkipped()
{
    // The course's car file ends with a blank line after a trailing space.
    const QString path = write("blank.txt", "-1 1 1\n\n1 2 3 4 5 6 7 8 10 1 1 1 \n \n");
    Scene scene;
    LoadError error;
    QVERIFY2(loadScene(path, scene, error), qPrintable(error.message()));
    QCOMPARE(scene.polygons.size(), size_t(1));
    QCOMPARE(scene.polygons[0].sourceLine, 3);
}

void TestSceneLoader::nonUnitLightIsKeptAndWarned()
{
    const QString path = write("car.txt", "-1 1 1\n0 0 0 0 10 0 10 10 0 65 8 0\n");
    Scene scene;
    LoadError error;
    QVERIFY(loadScene(path, scene, error));
    QCOMPARE(scene.lights[0].direction, glm::dvec3(-1, 1, 1));
    const auto warnings = sceneWarnings(scene);
    QCOMPARE(warnings.size(), size_t(1));
    QCOMPARE(warnings[0].line, 1);
    QVERIFY(warnings[0].what.find("length 1.732") != std::string::npos);
}

void TestSceneLoader::objTriangulatedWithMaterials()
{
    write("paint.mtl", "newmtl red\nKd 1 0 0\nnewmtl half\nKd 0.5 0.5 0.5\n");
    const QString path = write("square.obj", "# a square and a triangle\n"
                                             "mtllib paint.mtl\n"
                                             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                             "usemtl red\n"
                                             "f 1 2 3 4\n"
                                             "usemtl half\n"
                                             "f 1/1 2/2 -1/3\n");
    Scene scene;
    LoadError error;
    QVERIFY2(loadScene(path, scene, error), qPrintable(error.message()));
    QCOMPARE(scene.format, std::string("obj"));
    QCOMPARE(scene.polygons.size(), size_t(3)); // the quad in two, then the triangle
    QCOMPARE(scene.polygons[0].vertexCount, 3u);
    QCOMPARE(scene.polygons[0].reflectance, glm::dvec3(255, 0, 0));
    QCOMPARE(scene.polygons[2].reflectance, glm::dvec3(127.5f));
    QCOMPARE(scene.polygons[0].sourceLine, 8);
    QCOMPARE(scene.polygons[1].sourceLine, 8);
    QCOMPARE(scene.polygons[2].sourceLine, 10);
    // y up becomes y down: (1, 1, 0) -> (1, -1, 0); the last face's -1 is vertex 4.
    QCOMPARE(scene.vertex(2, 2), glm::dvec3(0, -1, -0.0f));
    QCOMPARE(scene.lights.size(), size_t(1));
    QCOMPARE(scene.lights[0].direction, glm::dvec3(0, 0, -1));
}

void TestSceneLoader::objWithoutMaterialIsGrey()
{
    const QString path = write("plain.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    Scene scene;
    LoadError error;
    QVERIFY2(loadScene(path, scene, error), qPrintable(error.message()));
    QCOMPARE(scene.polygons[0].reflectance, glm::dvec3(200));
}

void TestSceneLoader::objByContentWhateverTheName()
{
    const QString path = write("mesh.txt", "o tri\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    Scene scene;
    LoadError error;
    QVERIFY2(loadScene(path, scene, error), qPrintable(error.message()));
    QCOMPARE(scene.format, std::string("obj"));
}

void TestSceneLoader::objWithOrWithoutMaterialsReadsTheSameCorners()
{
    // Triangles, without materials and with a "usemtl" no mtllib defines (every face stays
    // grey): the scenes are the same, corner for corner. Negative and v/vt/vn corners, groups,
    // lines and a comment between the faces.
    const QByteArray body = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 -2\n"
                            "vt 0 0\nvn 0 0 1\n"
                            "g first\nf 1 2 3\n# between\nf 1/1 -2/1 -1/1\n"
                            "o second\nf 2//1 3//1 5//1\nl 1 2\nf -5/1/1 -3/1/1 -1/1/1\n";
    Scene fast, viaTinyobj;
    LoadError error;
    QVERIFY2(loadScene(write("fast.obj", body), fast, error), qPrintable(error.message()));
    QVERIFY2(loadScene(write("tiny.obj", "usemtl none\n" + body), viaTinyobj, error),
             qPrintable(error.message()));
    QCOMPARE(fast.polygons.size(), size_t(4));
    QCOMPARE(fast.vertices, viaTinyobj.vertices);
    QCOMPARE(fast.indices, viaTinyobj.indices);
    // By hand: -2 and -1 after five vertices are 4 and 5; then 1, 3, 5.
    QCOMPARE(fast.indices, (std::vector<uint32_t>{0, 1, 2, 0, 3, 4, 1, 2, 4, 0, 2, 4}));
    QCOMPARE(fast.vertices[4], glm::dvec3(0.5, -0.5, 2)); // y up and z turned
    for (size_t p = 0; p < fast.polygons.size(); ++p) {
        QCOMPARE(fast.polygons[p].firstIndex, viaTinyobj.polygons[p].firstIndex);
        QCOMPARE(fast.polygons[p].vertexCount, 3u);
        QCOMPARE(fast.polygons[p].reflectance, glm::dvec3(200));
        QCOMPARE(fast.polygons[p].reflectance, viaTinyobj.polygons[p].reflectance);
        QCOMPARE(fast.polygons[p].sourceLine + 1, viaTinyobj.polygons[p].sourceLine);
    }
    QCOMPARE(fast.polygons[1].sourceLine, 11);
    QCOMPARE(fast.polygons[3].sourceLine, 15);
    QCOMPARE(fast.lights.size(), viaTinyobj.lights.size());
    QCOMPARE(fast.lights[0].direction, viaTinyobj.lights[0].direction);
}

void TestSceneLoader::aQuadIsSplitAlongItsShorterDiagonal()
{
    // A kite 4 wide and 1 high: the diagonal 1-3 is 4 long, 2-4 is 1, so the split is along
    // 2-4: triangles (1, 2, 4) and (2, 3, 4). A pentagon is a fan from its first corner.
    const QString path = write("kite.obj", "v -2 0 0\nv 0 -0.5 0\nv 2 0 0\nv 0 0.5 0\n"
                                           "f 1 2 3 4\n"
                                           "v 0 0 1\nv 2 0 1\nv 3 1 1\nv 1 2 1\nv -1 1 1\n"
                                           "f 5 6 7 8 9\n");
    Scene scene;
    LoadError error;
    QVERIFY2(loadScene(path, scene, error), qPrintable(error.message()));
    QCOMPARE(scene.polygons.size(), size_t(5));
    QCOMPARE(scene.indices, (std::vector<uint32_t>{0, 1, 3, 1, 2, 3, 4, 5, 6, 4, 6, 7, 4, 7, 8}));
    QCOMPARE(scene.readWarnings.size(), size_t(0));
    // A face of a hundred thousand corners is refused at once (ear clipping took a minute).
    QByteArray big = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
    for (int i = 0; i < 100000; ++i)
        big += i % 3 == 0 ? " 1" : i % 3 == 1 ? " 2" : " 3";
    QVERIFY(!loadScene(write("big.obj", big + "\n"), scene, error));
    QCOMPARE(error.line, 4);
    QCOMPARE(error.what, QStringLiteral("a face of 100000 corners, more than the 1000 a face "
                                        "may have"));
}

void TestSceneLoader::aMaterialFileThatCannotBeReadIsAWarning()
{
    // Read all the same, grey, and the warning says why and which colour.
    QDir().mkpath(m_dir.filePath("folder.mtl"));
    QVERIFY(QFile::link(m_dir.filePath("loop-b.mtl"), m_dir.filePath("loop-a.mtl")));
    QVERIFY(QFile::link(m_dir.filePath("loop-a.mtl"), m_dir.filePath("loop-b.mtl")));
    const struct {
        const char* mtllib;
        const char* why;
    } cases[] = {
        {"missing.mtl", "cannot open the file: No such file or directory"},
        {"/dev/zero", "is not a regular file (a device, a pipe or a socket), so it is not read"},
        {"folder.mtl", "is a folder, not a file"},
        {"loop-a.mtl", "cannot open the file: Too many levels of symbolic links"},
    };
    for (const auto& c : cases) {
        const QString path = write("warned.obj", QByteArray("mtllib ") + c.mtllib +
                                                     "\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                     "f 1 2 3\n");
        Scene scene;
        LoadError error;
        QVERIFY2(loadScene(path, scene, error), qPrintable(error.message()));
        QCOMPARE(scene.polygons[0].reflectance, glm::dvec3(200));
        const std::vector<SceneWarning> warnings = sceneWarnings(scene);
        QCOMPARE(warnings.size(), size_t(1));
        QCOMPARE(QString::fromStdString(warnings[0].what),
                 QStringLiteral("mtllib '%1': %2; the faces it colours are grey (200 of 255)")
                     .arg(c.mtllib, c.why));
    }
    // A usemtl that the mtllib does not define.
    write("paint.mtl", "newmtl red\nKd 1 0 0\n");
    Scene scene;
    LoadError error;
    QVERIFY(loadScene(write("other.obj", "mtllib paint.mtl\nusemtl blue\nv 0 0 0\nv 1 0 0\n"
                                         "v 0 1 0\nf 1 2 3\n"),
                      scene, error));
    QCOMPARE(sceneWarnings(scene).size(), size_t(1));
    QCOMPARE(sceneWarnings(scene)[0].what,
             std::string("usemtl 'blue' names no material of the file's mtllib; its faces are "
                         "grey (200 of 255)"));
}

void TestSceneLoader::aFaceThatIsNotFlatIsAWarning()
{
    // The bent quad of the COMP261 test, as an OBJ face: drawn as two triangles, and said.
    const QString path = write("bent.obj", "v 0 0 0\nv 10 0 0\nv 10 10 5\nv 0 10 0\n"
                                           "f 1 2 3 4\n");
    Scene scene;
    LoadError error;
    QVERIFY2(loadScene(path, scene, error), qPrintable(error.message()));
    QCOMPARE(scene.polygons.size(), size_t(2));
    QCOMPARE(scene.readWarnings.size(), size_t(1));
    QCOMPARE(scene.readWarnings[0].line, 5);
    QCOMPARE(scene.readWarnings[0].what,
             std::string("1 face is not flat (the first: not planar: vertex 1 is 1.18 off the "
                         "plane its corners lie in most nearly); each is drawn as triangles"));
}

void TestSceneLoader::badInput_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("what");

    const QByteArray light = "0.4 -0.5 0.7681\r\n";
    const QByteArray triangle = "0 0 0 0 10 0 10 10 0 255 0 0\r\n";
    QTest::newRow("a word where a number belongs")
        << "word.txt" << light + triangle + "0 0 0 0 ten 0 10 10 0 255 0 0\r\n"
        << 3 << "'ten' is not a number";
    QTest::newRow("a number with letters after it")
        << "letters.txt" << QByteArray("0.4 -0.5 0.7x\n") + triangle << 1
        << "'0.7x' is not a number";
    QTest::newRow("commas in a format A line")
        << "commas.txt" << light + "0,0,0 0 10 0 10 10 0 255 0 0\r\n"
        << 2 << "'0,0,0' is not a number: this file's numbers are separated by spaces, not commas";
    QTest::newRow("commas in format A's light")
        << "commalight.txt" << QByteArray("0.4, -0.5, 0.7681\n") + triangle << 1
        << "'0.4,' is not a number: this file's numbers are separated by spaces, not commas";
    QTest::newRow("11 numbers on a polygon line")
        << "eleven.txt" << light + "0 0 0 0 10 0 10 10 0 255 0\r\n"
        << 2
        << "expected 3 numbers for each vertex and 3 for the reflectance (x1 y1 z1 x2 ... r g "
           "b; 12 for a triangle), found 11";
    QTest::newRow("two numbers on the light line")
        << "light2.txt" << QByteArray("0.4 -0.5\n") + triangle << 1
        << "expected the light direction as 3 numbers (x y z), found 2";
    QTest::newRow("NaN coordinate") << "nan.txt" << light + "0 0 nan 0 10 0 10 10 0 255 0 0\n"
                                    << 2 << "'nan' is not a finite number";
    QTest::newRow("Inf coordinate") << "inf.txt" << light + "0 0 0 0 -inf 0 10 10 0 255 0 0\n"
                                    << 2 << "'-inf' is not a finite number";
    QTest::newRow("a number too large for a double")
        << "huge.txt" << light + "0 0 0 0 1e999 0 10 10 0 255 0 0\n"
        << 2 << "'1e999' is too large a number";
    QTest::newRow("a coordinate too large to square")
        << "big.txt" << light + "0 0 0 0 1e20 0 10 10 0 255 0 0\n"
        << 2 << "'1e20' is too large (at most 1e15)";
    QTest::newRow("reflectance 300") << "r300.txt" << light + "0 0 0 0 10 0 10 10 0 300 0 0\n"
                                     << 2 << "reflectance '300' is outside 0-255";
    QTest::newRow("negative reflectance") << "rneg.txt" << light + "0 0 0 0 10 0 10 10 0 0 -1 0\n"
                                          << 2 << "reflectance '-1' is outside 0-255";
    QTest::newRow("a polygon of two vertices")
        << "two.txt" << light + triangle + "0 0 0 0 10 0 255 0 0\n"
        << 3 << "a polygon needs at least 3 vertices, this line has 2 (9 numbers)";
    QTest::newRow("a concave polygon")
        << "concave.txt" << light + "0 0 0 10 0 0 3 3 0 0 10 0 255 0 0\n"
        << 2 << "the polygon is not convex: it turns the other way at vertex 3";
    // The whole polygon's plane: Newell's N = (-50, -50, 200) (N_x = sum (y_i - y_j)(z_i + z_j)
    // = (0 - 10)(0 + 5) = -50, N_y = (0 - 5)(10 + 10) + (5 - 0)(10 + 0) = -50, N_z = (10 - 0)
    // (10 + 10) = 200), |N| = sqrt(45000) = 212.13, through the mean (5, 5, 1.25): every
    // corner lies 250 / 212.13 = 1.18 off it, the first of them vertex 1.
    QTest::newRow("a polygon that is not flat")
        << "bent.txt" << light + "0 0 0 10 0 0 10 10 5 0 10 0 255 0 0\n"
        << 2
        << "the polygon is not planar: vertex 1 is 1.18 off the plane its corners lie in "
           "most nearly";
    // A five-pointed star: each point turns the same way, and it goes twice round.
    QTest::newRow("a pentagram")
        << "star.txt"
        << light + "0 -100 0 58.78 80.9 0 -95.11 -30.9 0 95.11 -30.9 0 -58.78 80.9 0 255 0 0\n"
        << 2
        << "the polygon is not convex: its edges cross, going 2 times round (a star, not a "
           "polygon the edge lists can fill)";
    // v1, v2, v3 on one line, v4 lifted 50 off the plane of the rest: checked all the same.
    // N = (-10000, -10000, 80000) (from v3 to v4 and v4 to v5 alone), |N| = 81240.4, the mean
    // (100, 80, 10): v1 lies (1e6 + 8e5 - 8e5) / 81240.4 = 12.3 off, as far as any corner.
    QTest::newRow("a bent pentagon whose first three corners are on one line")
        << "bent5.txt" << light + "0 0 0 100 0 0 200 0 0 200 200 50 0 200 0 255 0 0\n"
        << 2
        << "the polygon is not planar: vertex 1 is 12.3 off the plane its corners lie in "
           "most nearly";
    QTest::newRow("a triangle too small to compute with")
        << "tiny.txt" << light + "0 0 0 0 1e-300 0 1e-300 1e-300 0 255 0 0\n"
        << 2
        << "the polygon is too small to compute with: its edges are about 1e-300 long, and "
           "its normal (v2 - v1) x (v3 - v2) is below what a double holds";
    QTest::newRow("an empty file") << "empty.txt" << QByteArray() << 1 << "the file is empty";
    QTest::newRow("only blank lines")
        << "blanks.txt" << QByteArray("\r\n  \r\n\r\n") << 1 << "the file is empty";
    QTest::newRow("only a light line")
        << "lightonly.txt" << light << 2 << "the file has a light but no polygons";
    QTest::newRow("a zero light vector")
        << "zero.txt" << QByteArray("0 0 0\n") + triangle << 1
        << "the light direction (0, 0, 0) has no length, so it points nowhere";
    QTest::newRow("format B count too high")
        << "count.txt"
        << QByteArray("3\n200,0,0,0,0,0,0,10,0,10,10,0\n0,0,200,0,0,0,0,10,0,10,10,0\n1,1,1") << 1
        << "the count line says 3 polygons, the file has 2";
    QTest::newRow("format B without its light line")
        << "nolight.txt" << QByteArray("1\n200,0,0,0,0,0,0,10,0,10,10,0\n") << 2
        << "expected the light direction x,y,z as the last line, found 12 fields";
    QTest::newRow("format B empty field")
        << "field.txt" << QByteArray("1\n200,,0,0,0,0,0,10,0,10,10,0\n1,1,1") << 2
        << "an empty field where a number belongs";
    QTest::newRow("format B zero light")
        << "bzero.txt" << QByteArray("1\n200,0,0,0,0,0,0,10,0,10,10,0\n0,0.0,-0") << 3
        << "the light direction (0, 0, 0) has no length, so it points nowhere";
    QTest::newRow("binary garbage with NUL bytes")
        << "image.txt" << QByteArray("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16) << 3
        << "binary data (a NUL byte at offset 8), not a text scene file";
    QTest::newRow("binary garbage without NUL bytes")
        << "noise.txt" << QByteArray("\xff\xfe\x81\x92 \xc3\x28 7\n") << 1
        << "'\\xff\\xfe\\x81\\x92' is not a number";
    QTest::newRow("OBJ vertex with a word")
        << "word.obj" << QByteArray("v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n") << 2
        << "'zero' is not a number";
    QTest::newRow("OBJ vertex with NaN")
        << "nan.obj" << QByteArray("v 0 0 0\nv 1 NaN 0\nv 0 1 0\nf 1 2 3\n") << 2
        << "'NaN' is not a finite number";
    QTest::newRow("OBJ vertex with two numbers")
        << "short.obj" << QByteArray("v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n") << 1
        << "a vertex needs x y z, this one has 2 numbers";
    QTest::newRow("OBJ face of two vertices")
        << "edge.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n") << 4
        << "a face needs at least 3 vertices, this one has 2";
    QTest::newRow("OBJ face naming a vertex that is not there")
        << "index.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n") << 4
        << "vertex '9' does not exist: 3 vertices come before this face";
    QTest::newRow("OBJ face that goes round twice")
        << "twice.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 1 2 3\n") << 4
        << "the face is not convex: its edges cross, going 2 times round (a star, not a polygon "
           "the edge lists can fill)";
    QTest::newRow("OBJ face that overlaps itself")
        << "overlap.obj" << QByteArray("v 0 0 0\nv 2 0 0\nv 0 2 0\nv 2 2 0\nf 1 2 3 4\n") << 5
        << "the face is not convex: its edges cross, so that its area cancels out (a bow tie)";
    QTest::newRow("format B with no polygons")
        << "zero.txt" << QByteArray("0\n0,0,-1\n") << 1
        << "the count line says '0' polygons: it is a whole number of polygons, 1 or more";
    QTest::newRow("format B with a count of -1")
        << "minus.txt" << QByteArray("-1\n1,1,1,0,0,0,0,1,0,1,1,0\n0,0,-1\n") << 1
        << "the count line says '-1' polygons: it is a whole number of polygons, 1 or more";
    QTest::newRow("OBJ without faces") << "nofaces.obj" << QByteArray("v 0 0 0\nv 1 0 0\n") << 2
                                       << "the file has no faces (f lines), so there is nothing "
                                          "to draw";
}

void TestSceneLoader::badInput()
{
    QFETCH(QString, name);
    QFETCH(QByteArray, bytes);
    QFETCH(int, line);
    QFETCH(QString, what);
    const QString path = write(name, bytes);
    Scene scene;
    LoadError error;
    QVERIFY(!loadScene(path, scene, error));
    QCOMPARE(error.what, what);
    QCOMPARE(error.line, line);
    QCOMPARE(error.file, path);
    QCOMPARE(error.message(), QStringLiteral("%1:%2: error: %3").arg(path).arg(line).arg(what));
    QVERIFY(scene.polygons.empty() && scene.vertices.empty() && scene.lights.empty());
}

void TestSceneLoader::missingFile()
{
    Scene scene;
    LoadError error;
    const QString path = m_dir.filePath("not-there.txt");
    QVERIFY(!loadScene(path, scene, error));
    QCOMPARE(error.message(), path + ":0: error: cannot open the file: No such file or directory");
}

void TestSceneLoader::folderIsNotAScene()
{
    Scene scene;
    LoadError error;
    QVERIFY(!loadScene(m_dir.path(), scene, error));
    QCOMPARE(error.what, QStringLiteral("is a folder, not a file"));
}

void TestSceneLoader::unreadableFile()
{
    if (geteuid() == 0)
        QSKIP("root reads any file, so permissions cannot make one unreadable");
    const QString path = write("secret.txt", "0 0 -1\n0 0 0 0 10 0 10 10 0 255 0 0\n");
    QFile::setPermissions(path, QFileDevice::Permissions());
    Scene scene;
    LoadError error;
    QVERIFY(!loadScene(path, scene, error));
    QCOMPARE(error.message(), path + ":0: error: cannot open the file: Permission denied");
}

void TestSceneLoader::hugeLine()
{
    // 50 MB of digits and spaces on line 2: refused before any parsing.
    QByteArray bytes = "0.4 -0.5 0.7681\n";
    bytes += QByteArray(50 * 1024 * 1024, '7');
    bytes += "\n";
    const QString path = write("huge.txt", bytes);
    Scene scene;
    LoadError error;
    QVERIFY(!loadScene(path, scene, error));
    QCOMPARE(error.line, 2);
    QCOMPARE(error.what, QStringLiteral("the line is 52428800 characters long, more than a scene "
                                        "file line can be (1048576)"));
}

void TestSceneLoader::failureKeepsThePreviousScene()
{
    Scene scene;
    LoadError error;
    QVERIFY(loadScene(write("good.txt", "0 0 -1\n0 0 0 0 10 0 10 10 0 255 0 0\n"), scene, error));
    // The bad line comes after good ones: none of them may be kept.
    const QString bad =
        write("late.txt", "0 0 -1\n1 1 1 1 9 1 9 9 1 1 2 3\n2 2 2 2 9 2 9 9 2 1 2 3\n1 2\n");
    QVERIFY(!loadScene(bad, scene, error));
    QCOMPARE(error.line, 4);
    QCOMPARE(scene.polygons.size(), size_t(1));
    QCOMPARE(scene.vertex(0, 1), glm::dvec3(0, 10, 0));
    QVERIFY(scene.sourcePath.ends_with("good.txt"));
}

QTEST_APPLESS_MAIN(TestSceneLoader)
#include "tst_sceneloader.moc"

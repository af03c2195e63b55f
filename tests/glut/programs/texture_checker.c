/* A procedural checkerboard texture (32x32 texels, 4-texel squares, tinted), GL_NEAREST with
 * GL_REPEAT, on a square facing the viewer and a second one turned away in perspective, GL_DECAL,
 * flat shading: the classic texture-mapping first program. */
#include <GL/glut.h>

#define W 32
static GLubyte image[W][W][4];

static void init(void) {
  for (int i = 0; i < W; ++i)
    for (int j = 0; j < W; ++j) {
      GLubyte c = (GLubyte)((((i & 0x4) == 0) ^ ((j & 0x4) == 0)) * 255);
      image[i][j][0] = c; image[i][j][1] = (GLubyte)(c / 2 + 40); image[i][j][2] = (GLubyte)(255 - c / 3); image[i][j][3] = 255;
    }
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, W, W, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f); glVertex3f(-2.1f, -1.1f, 0.0f);
  glTexCoord2f(0.0f, 1.5f); glVertex3f(-2.1f, 0.9f, 0.0f);
  glTexCoord2f(1.5f, 1.5f); glVertex3f(-0.1f, 0.9f, 0.0f);
  glTexCoord2f(1.5f, 0.0f); glVertex3f(-0.1f, -1.1f, 0.0f);
  glTexCoord2f(0.0f, 0.0f); glVertex3f(0.8f, -1.0f, 0.0f);
  glTexCoord2f(0.0f, 2.0f); glVertex3f(0.8f, 1.0f, 0.0f);
  glTexCoord2f(2.0f, 2.0f); glVertex3f(2.2f, 1.0f, -1.6f);
  glTexCoord2f(2.0f, 0.0f); glVertex3f(2.2f, -1.0f, -1.6f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, (GLsizei)w, (GLsizei)h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(55.0, (GLfloat)w / (GLfloat)h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.9f);
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(256, 200);
  glutCreateWindow(argv[0]);
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}

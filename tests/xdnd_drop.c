/* A file dropped onto a chapter's window, as a file manager drops it, for the window/drop test:
 * an X client that speaks the source's side of the XDND protocol (freedesktop.org's Drag and
 * Drop Protocol for the X Window System, version 5) to the window that says it takes drops (its
 * XdndAware property, which GLFW sets), and a screenshot of the whole screen. Xvfb has no drag
 * source of its own. Built only for the test.
 *
 *   xdnd_drop drop FILE      drops FILE (an absolute path) on the first XdndAware window
 *   xdnd_drop shot OUT.ppm   writes the screen as a binary PPM
 *
 * Exit 0 when the target said it accepted the drop and finished it; 1 with a message otherwise.
 */
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static void pause_ms(long ms) {
  struct timespec t = {ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&t, NULL);
}

/* The first window below `w` (depth first) that carries the XdndAware property. */
static Window find_aware(Display* display, Window w, Atom aware) {
  Atom type = None;
  int format = 0;
  unsigned long count = 0;
  unsigned long after = 0;
  unsigned char* data = NULL;
  if (XGetWindowProperty(display, w, aware, 0, 1, False, AnyPropertyType, &type, &format, &count,
                         &after, &data) == Success &&
      data != NULL) {
    XFree(data);
    if (count > 0) return w;
  }
  Window root = None;
  Window parent = None;
  Window* children = NULL;
  unsigned int n = 0;
  if (!XQueryTree(display, w, &root, &parent, &children, &n)) return None;
  Window found = None;
  for (unsigned int i = 0; i < n && found == None; ++i) {
    found = find_aware(display, children[i], aware);
  }
  if (children != NULL) XFree(children);
  return found;
}

static void send_message(Display* display, Window target, Atom type, long l0, long l1, long l2,
                         long l3, long l4) {
  XEvent event;
  memset(&event, 0, sizeof event);
  event.xclient.type = ClientMessage;
  event.xclient.window = target;
  event.xclient.message_type = type;
  event.xclient.format = 32;
  event.xclient.data.l[0] = l0;
  event.xclient.data.l[1] = l1;
  event.xclient.data.l[2] = l2;
  event.xclient.data.l[3] = l3;
  event.xclient.data.l[4] = l4;
  XSendEvent(display, target, False, NoEventMask, &event);
  XFlush(display);
}

/* file:// and the path, its bytes outside [A-Za-z0-9/._-] percent-encoded (RFC 8089). */
static char* file_uri(const char* path) {
  char* uri = malloc(strlen(path) * 3 + 16);
  if (uri == NULL) return NULL;
  char* out = uri + sprintf(uri, "file://");
  for (const unsigned char* p = (const unsigned char*)path; *p != 0; ++p) {
    if ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
        strchr("/._-", *p) != NULL) {
      *out++ = (char)*p;
    } else {
      out += sprintf(out, "%%%02X", *p);
    }
  }
  strcpy(out, "\r\n");
  return uri;
}

static int drop(Display* display, const char* path) {
  if (path[0] != '/') {
    fprintf(stderr, "xdnd_drop: %s is not an absolute path\n", path);
    return 1;
  }
  const Window root = DefaultRootWindow(display);
  const Atom aware = XInternAtom(display, "XdndAware", False);
  const Atom enter = XInternAtom(display, "XdndEnter", False);
  const Atom position = XInternAtom(display, "XdndPosition", False);
  const Atom status = XInternAtom(display, "XdndStatus", False);
  const Atom drop_atom = XInternAtom(display, "XdndDrop", False);
  const Atom finished = XInternAtom(display, "XdndFinished", False);
  const Atom selection = XInternAtom(display, "XdndSelection", False);
  const Atom copy = XInternAtom(display, "XdndActionCopy", False);
  const Atom uri_list = XInternAtom(display, "text/uri-list", False);
  /* The program may still be opening its window. */
  Window target = None;
  for (const double until = now() + 30.0; target == None && now() < until; pause_ms(100)) {
    target = find_aware(display, root, aware);
  }
  if (target == None) {
    fprintf(stderr, "xdnd_drop: no window takes drops (none has XdndAware) after 30 s\n");
    return 1;
  }
  XWindowAttributes attributes;
  XGetWindowAttributes(display, target, &attributes);
  int x = 0;
  int y = 0;
  Window child = None;
  XTranslateCoordinates(display, target, root, attributes.width / 2, attributes.height / 2, &x,
                        &y, &child);
  char* uri = file_uri(path);
  if (uri == NULL) return 1;
  /* The source's own window owns the selection the target reads the file's name from. */
  const Window source = XCreateSimpleWindow(display, root, 0, 0, 1, 1, 0, 0, 0);
  XSelectInput(display, source, PropertyChangeMask);
  XSetSelectionOwner(display, selection, source, CurrentTime);
  send_message(display, target, enter, (long)source, 5L << 24, (long)uri_list, None, None);
  send_message(display, target, position, (long)source, 0, ((long)x << 16) | (y & 0xffff),
               CurrentTime, (long)copy);
  int accepted = 0;
  int done = 0;
  for (const double until = now() + 30.0; !done && now() < until;) {
    if (XPending(display) == 0) {
      pause_ms(10);
      continue;
    }
    XEvent event;
    XNextEvent(display, &event);
    if (event.type == ClientMessage && event.xclient.message_type == status) {
      if ((event.xclient.data.l[1] & 1) == 0) {
        fprintf(stderr, "xdnd_drop: the window refused the drop (XdndStatus without accept)\n");
        break;
      }
      if (!accepted) send_message(display, target, drop_atom, (long)source, 0, CurrentTime, 0, 0);
      accepted = 1;
    } else if (event.type == SelectionRequest) {
      /* The target asks for the dropped file's name as text/uri-list. */
      XSelectionRequestEvent* request = &event.xselectionrequest;
      XEvent reply;
      memset(&reply, 0, sizeof reply);
      reply.xselection.type = SelectionNotify;
      reply.xselection.requestor = request->requestor;
      reply.xselection.selection = request->selection;
      reply.xselection.target = request->target;
      reply.xselection.time = request->time;
      reply.xselection.property = None;
      if (request->target == uri_list) {
        XChangeProperty(display, request->requestor, request->property, uri_list, 8,
                        PropModeReplace, (const unsigned char*)uri, (int)strlen(uri));
        reply.xselection.property = request->property;
      }
      XSendEvent(display, request->requestor, False, NoEventMask, &reply);
      XFlush(display);
    } else if (event.type == ClientMessage && event.xclient.message_type == finished) {
      done = 1;
    }
  }
  free(uri);
  if (!done) {
    fprintf(stderr, "xdnd_drop: the drop of %s did not finish (%s)\n", path,
            accepted ? "accepted, no XdndFinished" : "no XdndStatus that accepts it");
    return 1;
  }
  printf("dropped %s\n", path);
  return 0;
}

static int shot(Display* display, const char* out_path) {
  const Window root = DefaultRootWindow(display);
  XWindowAttributes attributes;
  XGetWindowAttributes(display, root, &attributes);
  XImage* image = XGetImage(display, root, 0, 0, (unsigned int)attributes.width,
                            (unsigned int)attributes.height, AllPlanes, ZPixmap);
  if (image == NULL) {
    fprintf(stderr, "xdnd_drop: cannot read the screen\n");
    return 1;
  }
  FILE* out = fopen(out_path, "wb");
  if (out == NULL) {
    fprintf(stderr, "xdnd_drop: cannot write %s\n", out_path);
    return 1;
  }
  fprintf(out, "P6\n%d %d\n255\n", attributes.width, attributes.height);
  for (int y = 0; y < attributes.height; ++y) {
    for (int x = 0; x < attributes.width; ++x) {
      const unsigned long pixel = XGetPixel(image, x, y);
      const unsigned char rgb[3] = {(unsigned char)((pixel & image->red_mask) >> 16),
                                    (unsigned char)((pixel & image->green_mask) >> 8),
                                    (unsigned char)(pixel & image->blue_mask)};
      fwrite(rgb, 1, 3, out);
    }
  }
  fclose(out);
  XDestroyImage(image);
  return 0;
}

int main(int argc, char** argv) {
  if (argc != 3 || (strcmp(argv[1], "drop") != 0 && strcmp(argv[1], "shot") != 0)) {
    fprintf(stderr, "usage: xdnd_drop drop FILE | xdnd_drop shot OUT.ppm\n");
    return 2;
  }
  Display* display = XOpenDisplay(NULL);
  if (display == NULL) {
    fprintf(stderr, "xdnd_drop: cannot open the display (DISPLAY=%s)\n",
            getenv("DISPLAY") ? getenv("DISPLAY") : "");
    return 1;
  }
  const int rc = strcmp(argv[1], "drop") == 0 ? drop(display, argv[2]) : shot(display, argv[2]);
  XCloseDisplay(display);
  return rc;
}

// Typesets the pages' formulas with the site's own copy of KaTeX (Debian's libjs-katex).
// pymdownx.arithmatex (generic mode) leaves each formula in an element of class "arithmatex":
// inline as \( ... \) in a span, display as \[ ... \] in a div. Only those are rendered, so a
// dollar sign anywhere else on a page (in code, in a table) stays as it is.
(function () {
  "use strict";
  function typeset(root) {
    var formulas = (root || document).querySelectorAll(".arithmatex");
    for (var i = 0; i < formulas.length; i++) {
      window.renderMathInElement(formulas[i], {
        delimiters: [
          { left: "\\[", right: "\\]", display: true },
          { left: "\\(", right: "\\)", display: false }
        ],
        throwOnError: false
      });
    }
  }
  if (typeof window.document$ !== "undefined" && window.document$.subscribe) {
    window.document$.subscribe(function () { typeset(document); });  // Material's instant pages
  } else if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", function () { typeset(document); });
  } else {
    typeset(document);
  }
})();

// placeholder so the module has a translation unit until its first source lands
namespace optio::executor {}
